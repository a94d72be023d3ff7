#include <gtest/gtest.h>

#include <string>
#include <thread>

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
      command.yaw_rate_rad_s = 0.2;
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

TEST(Determinism, WorldsOnThreadsGiveTheSameLogAsOneAfterAnother) {
  const std::string sequential = RunLog(9, 5.0, false);
  std::string a, b;
  std::thread first([&] { a = RunLog(9, 5.0, false); });
  std::thread second([&] { b = RunLog(9, 5.0, false); });
  first.join();
  second.join();
  EXPECT_EQ(a, sequential);
  EXPECT_EQ(b, sequential);
}

TEST(Determinism, SensorsDoNotChangeThePhysics) {
  EXPECT_EQ(RunLog(7, 3.0, false), RunLog(7, 3.0, true));
}

TEST(Determinism, AnotherSeedGivesAnotherRun) {
  EXPECT_NE(RunLog(7, 5.0, false), RunLog(8, 5.0, false));
}

TEST(Determinism, SameSeedGivesIdenticalNoisyFrames) {
  // The default camera's flaws (noise, exposure, losses) are all drawn from the seed.
  Scenario scenario = LoadScenario(kDefault, 5);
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

namespace talon::sim {
namespace {

TEST(GroundTruthLog, FormatsFixedPointJsonWithoutNegativeZero) {
  GroundTruth truth;
  truth.time_s = 1.5;
  truth.v_wind_W = Eigen::Vector3d(3.0, -1e-9, 0.25);
  truth.uavs.push_back(
      {"uav1", {1, 2, 3}, {0, 0, 0}, Eigen::Quaterniond::Identity(), false, false});
  truth.balloons.push_back({4, {50, 20, 2.5}, 0.45, Colour{}, true});
  EXPECT_EQ(GroundTruthLog::FormatSnapshot(truth),
            "{\"t\":1.500000,\"wind\":[3.000000,0.000000,0.250000],\"uavs\":[{\"name\":\"uav1\","
            "\"p_WB\":[1.000000,2.000000,3.000000],\"v_WB\":[0.000000,0.000000,0.000000],"
            "\"q_WB\":[1.000000,0.000000,0.000000,0.000000],\"crashed\":false}],\"balloons\":"
            "[{\"id\":4,\"p_WT\":[50.000000,20.000000,2.500000],\"popped\":true}]}");
  SimEvent pop{2.0, SimEvent::Kind::kPop, SimEvent::Cause::kNone, 0, 4, -1};
  EXPECT_EQ(GroundTruthLog::FormatEvent(pop),
            "{\"t\":2.000000,\"event\":\"pop\",\"uav\":0,\"balloon\":4,\"other_uav\":-1,"
            "\"cause\":\"none\"}");
}

TEST(DefaultScenario, IsQuietWhileTheUavWaitsOnTheGround) {
  // given the default scenario with its UAV landed and no command, for a minute of gusts
  World world(LoadScenario(kDefault, 11));
  world.SetSensorsEnabled(false);
  world.StepFor(60.0);
  // then nothing happens: no event, the UAV stays in the take-off zone, poles stand
  EXPECT_TRUE(world.events().empty());
  const ArenaSpec& arena = world.scenario().arena;
  const Eigen::Vector2d p = world.true_state(0).p_WB.head<2>();
  EXPECT_TRUE((p.array() >= arena.takeoff_min_W.array()).all() &&
              (p.array() <= (arena.takeoff_min_W + arena.takeoff_size_m).array()).all());
  for (int b = 0; b < world.balloon_count(); ++b) {
    const Eigen::Vector3d lean = world.balloon(b).p_WT() - world.balloon(b).p_W_base();
    EXPECT_GT(lean.normalized().z(), std::cos(0.3)) << "balloon " << b;
  }
}

}  // namespace
}  // namespace talon::sim
