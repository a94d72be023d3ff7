// MissionScorer judges approaches where the vehicle really flies: its aim points are in the
// vehicle's estimate, whose frame the GNSS bias moves.
#include "tools/mission/mission_scorer.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "nodes/mission/mission_runtime.hpp"
#include "nodes/mission/mission_setup.hpp"
#include "sim/scenario_loader.hpp"
#include "sim/world.hpp"

namespace talon::tools {
namespace {

/// The one-balloon fixture with a GNSS bias of 3 m (one sigma) per axis, so the estimate's
/// frame is metres off the world's.
sim::Scenario BiasedFixture() {
  sim::Scenario scenario =
      sim::LoadScenario(std::string(TALON_TOOLS_TEST_DATA) + "/run/one_balloon.xml");
  scenario.uavs.at(0).estimator.gnss.bias_std_m = 3.0;
  return scenario;
}

TEST(MissionScorer, AnApproachIsScoredWhereTheEstimatesFrameReallyPutsItsAimPoint) {
  const sim::Scenario scenario = BiasedFixture();
  sim::World world(scenario);
  world.StepFor(1.0);
  const Eigen::Vector3d error_W = world.true_state(0).p_WB - world.estimated_state(0).p_WB;
  ASSERT_GT(error_W.norm(), 1.5) << "the seed's bias must exceed the gate for this test to bite";
  const Eigen::Vector3d p_W_balloon = world.balloon(0).p_WT();
  MissionScorer scorer(
      scenario, nodes::MissionRuntime::FenceFor(nodes::MissionSetup{}, nodes::MissionParams{}));
  // The balloon as the estimate places it: at the balloon, not a false approach.
  scorer.ScoreApproaches(world, 0, {{1.0, 1, p_W_balloon - error_W}});
  EXPECT_EQ(scorer.Summarise(world).false_approaches, 0);
  // The balloon's true place read as an estimate: the vehicle flies error_W off it.
  scorer.ScoreApproaches(world, 0, {{1.0, 1, p_W_balloon - error_W}, {1.0, 2, p_W_balloon}});
  EXPECT_EQ(scorer.Summarise(world).false_approaches, 1);
}

}  // namespace
}  // namespace talon::tools
