#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "sim/world.hpp"
#include "test_scenarios.hpp"

namespace talon::sim {
namespace {

// A UAV hovering 10 m west of a balloon at the spike's height, offset sideways by
// lateral_m, then flying east at 2 m/s until its spike's tip is 0.3 m past the balloon's
// centre (before its body could reach the balloon).
std::unique_ptr<World> SpikePass(double lateral_m, double vertical_m = 0.0) {
  Scenario scenario = testing::HoveringUav({40, 20 + lateral_m, 3.0 + vertical_m});
  BalloonSpec balloon;
  balloon.p_W_base = {50, 20};
  balloon.height_m = 3.0;
  scenario.balloons.push_back(balloon);
  auto world = std::make_unique<World>(scenario);
  world->StepFor(1.0);
  VelocityCommand command;
  command.v = Eigen::Vector3d(2, 0, 0);
  world->SetCommand(0, command);
  const MultirotorParams& params = world->multirotor(0).params();
  const double tip_ahead_m = params.spike_base_B.x() + params.spike_length_m;
  while (world->true_state(0).p_WB.x() + tip_ahead_m < 50.3 && world->time_s() < 20.0) {
    world->Step();
  }
  return world;
}

int Count(const World& world, SimEvent::Kind kind) {
  return static_cast<int>(std::count_if(world.events().begin(), world.events().end(),
                                        [&](const SimEvent& e) { return e.kind == kind; }));
}

TEST(WorldEvents, SpikePassThroughTheCentrePopsTheBalloon) {
  const auto pass = SpikePass(0.0);
  const World& world = *pass;
  ASSERT_EQ(Count(world, SimEvent::Kind::kPop), 1);
  const SimEvent& pop = world.events().front();
  EXPECT_EQ(pop.uav_index, 0);
  EXPECT_EQ(pop.balloon_id, 0);
  EXPECT_GT(pop.time_s, 1.0);
  EXPECT_TRUE(world.balloon(0).popped());
  EXPECT_EQ(Count(world, SimEvent::Kind::kCrash), 0);
}

TEST(WorldEvents, SpikePassHalfAMetreWideDoesNotPop) {
  for (const double offset_m : {0.5, -0.5}) {
    const auto pass = SpikePass(offset_m);
    const World& world = *pass;
    EXPECT_EQ(Count(world, SimEvent::Kind::kPop), 0) << offset_m;
    EXPECT_EQ(Count(world, SimEvent::Kind::kCrash), 0) << offset_m;
    EXPECT_FALSE(world.balloon(0).popped());
  }
}

TEST(WorldEvents, SpikePassHalfAMetreHighDoesNotPop) {
  const auto pass = SpikePass(0.0, 0.5);
  const World& world = *pass;
  EXPECT_EQ(Count(world, SimEvent::Kind::kPop), 0);
}

TEST(WorldEvents, FlyingIntoAPoleIsACrash) {
  // given a UAV 1 m below a balloon's centre, flying through the pole
  Scenario scenario = testing::HoveringUav({40, 20, 2.0});
  BalloonSpec balloon;
  balloon.p_W_base = {50, 20};
  balloon.height_m = 4.0;
  scenario.balloons.push_back(balloon);
  World world(scenario);
  VelocityCommand command;
  command.v = Eigen::Vector3d(2, 0, 0);
  world.SetCommand(0, command);
  world.StepFor(10.0);
  ASSERT_EQ(Count(world, SimEvent::Kind::kCrash), 1);
  const auto crash =
      std::find_if(world.events().begin(), world.events().end(),
                   [](const SimEvent& e) { return e.kind == SimEvent::Kind::kCrash; });
  EXPECT_EQ(crash->cause, SimEvent::Cause::kPole);
  EXPECT_EQ(crash->balloon_id, 0);
  EXPECT_TRUE(world.true_state(0).crashed);
  EXPECT_TRUE(world.true_state(0).motors_off);
}

TEST(WorldEvents, TouchingANetIsANetContactAndACrash) {
  Scenario scenario = testing::HoveringUav({5, 20, 5.0});
  World world(scenario);
  VelocityCommand command;
  command.v = Eigen::Vector3d(-2, 0, 0);
  world.SetCommand(0, command);
  world.StepFor(6.0);
  ASSERT_EQ(Count(world, SimEvent::Kind::kNetContact), 1);
  EXPECT_EQ(Count(world, SimEvent::Kind::kCrash), 1);
  // the box's face touched the net at x = 0: centre within half the box of it
  EXPECT_LT(world.true_state(0).p_WB.x(), 0.8);
}

TEST(WorldEvents, FailedUavFallsAndCrashesOnTheGround) {
  Scenario scenario = testing::HoveringUav({30, 20, 10.0});
  scenario.faults.uav_failures.push_back({0, 1.0});
  World world(scenario);
  world.StepFor(5.0);
  ASSERT_GE(world.events().size(), 2u);
  EXPECT_EQ(world.events()[0].kind, SimEvent::Kind::kUavFailure);
  EXPECT_NEAR(world.events()[0].time_s, 1.0, 0.003);
  EXPECT_EQ(world.events()[1].kind, SimEvent::Kind::kCrash);
  EXPECT_EQ(world.events()[1].cause, SimEvent::Cause::kGround);
  // and it comes to rest on the ground
  EXPECT_LT(world.true_state(0).p_WB.z(), 0.5);
}

TEST(WorldEvents, TwoUavsColliding) {
  Scenario scenario = testing::HoveringUav({30, 20, 5.0});
  scenario.uavs.push_back(scenario.uavs.front());
  scenario.uavs.back().name = "uav2";
  scenario.uavs.back().p_WB = {36, 20, 5.0};
  World world(scenario);
  VelocityCommand east;
  east.v = Eigen::Vector3d(2, 0, 0);
  world.SetCommand(0, east);
  world.StepFor(5.0);
  ASSERT_EQ(Count(world, SimEvent::Kind::kCrash), 2);
  EXPECT_EQ(world.events()[0].cause, SimEvent::Cause::kUav);
  EXPECT_EQ(world.events()[0].other_uav_index, 1);
}

TEST(WorldEvents, GentleTakeOffFromTheGroundIsNoCrash) {
  Scenario scenario = testing::HoveringUav({6, 20, 0.3});
  scenario.wind.mean_speed_m_s = 5.0;
  scenario.wind.gust_std_m_s = 1.0;
  World world(scenario);
  // given a UAV landed in the wind, it stays put with its motors idle
  world.StepFor(1.0);
  EXPECT_NEAR(world.true_state(0).p_WB.x(), 6.0, 0.01);
  EXPECT_LT(world.multirotor(0).TotalThrust_N(), 1e-6);
  VelocityCommand up;
  up.v = Eigen::Vector3d(0, 0, 1.5);
  world.SetCommand(0, up);
  world.StepFor(6.0);
  EXPECT_TRUE(world.events().empty());
  EXPECT_GT(world.true_state(0).p_WB.z(), 5.0);
}

}  // namespace
}  // namespace talon::sim
