#include <gtest/gtest.h>

#include <string>

#include "sim/ground_truth_log.hpp"
#include "sim/scenario_loader.hpp"
#include "sim/world.hpp"

namespace talon::sim {
namespace {

const std::string kDefault = std::string(TALON_SOURCE_DIR) + "/sim/scenarios/mbzirc2020.xml";

// Runs the default scenario with a scripted flight (take off, cruise, turn) and returns its
// ground-truth log: a snapshot every 0.1 s plus every event.
std::string RunLog(std::uint64_t seed, double duration_s, bool sensors) {
  World world(LoadScenario(kDefault, seed));
  world.SetSensorsEnabled(sensors);
  std::string log;
  std::size_t events_logged = 0;
  const auto steps_per_sample = static_cast<std::int64_t>(std::llround(0.1 / world.step_s()));
  while (world.time_s() < duration_s) {
    VelocityCommand command;
    if (world.time_s() < 4.0) {
      command.v = Eigen::Vector3d(0, 0, 1.5);
    } else {
      command.v = Eigen::Vector3d(3, 0, 0);
      command.frame = CommandFrame::kBody;
      command.yaw_rate_radps = 0.2;
    }
    world.SetCommand(0, command);
    world.Step();
    for (; events_logged < world.events().size(); ++events_logged) {
      log += GroundTruthLog::FormatEvent(world.events()[events_logged]) + "\n";
    }
    if (world.step_count() % steps_per_sample == 0) {
      log += GroundTruthLog::FormatSnapshot(world.ground_truth()) + "\n";
    }
  }
  return log;
}

TEST(Determinism, SameScenarioAndSeedGiveByteIdenticalGroundTruth) {
  const std::string first = RunLog(7, 20.0, false);
  const std::string second = RunLog(7, 20.0, false);
  ASSERT_GT(first.size(), 10000u);
  EXPECT_EQ(first, second);
}

TEST(Determinism, SensorsDoNotChangeThePhysics) {
  EXPECT_EQ(RunLog(7, 3.0, false), RunLog(7, 3.0, true));
}

TEST(Determinism, AnotherSeedGivesAnotherRun) {
  EXPECT_NE(RunLog(7, 5.0, false), RunLog(8, 5.0, false));
}

TEST(Determinism, SameSeedGivesIdenticalNoisyFrames) {
  Scenario scenario = LoadScenario(kDefault, 5);
  scenario.uavs[0].cameras[0].noise_std = 4.0;
  scenario.uavs[0].p_WB.z() = 3.0;
  auto frame_after = [&](double t_s) {
    World world(scenario);
    world.StepFor(t_s);
    return world.TakeCameraFrames(0).back().image.clone();
  };
  const cv::Mat a = frame_after(0.5);
  const cv::Mat b = frame_after(0.5);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace talon::sim
