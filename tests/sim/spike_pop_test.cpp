// Only the spike's tip pops a balloon, and only closing faster than the balloon's pop speed;
// the shaft, a slow tip and the airframe push it on its pole (sim/world_balloon_contacts.cpp).
#include <gtest/gtest.h>

#include <algorithm>

#include "sim/world.hpp"
#include "test_scenarios.hpp"

namespace talon::sim {
namespace {

constexpr double kBalloonX_m = 50.0;
constexpr double kBalloonY_m = 20.0;
constexpr double kBalloonHeight_m = 3.0;

int Count(const World& world, SimEvent::Kind kind) {
  return static_cast<int>(std::count_if(world.events().begin(), world.events().end(),
                                        [&](const SimEvent& e) { return e.kind == kind; }));
}

// One balloon at (50, 20) at the spike's height, in still air, and a UAV hovering so that
// the spike's tip is `gap_m` west of the balloon's skin (offset north by `north_m`).
Scenario TipBeforeTheBalloon(double gap_m, double north_m, double pop_speed_m_s) {
  const MultirotorParams airframe;
  const double tip_ahead_m = airframe.spike_base_B.x() + airframe.spike_length_m;
  BalloonSpec balloon;
  balloon.p_W_base = {kBalloonX_m, kBalloonY_m};
  balloon.height_m = kBalloonHeight_m;
  balloon.pop_speed_m_s = pop_speed_m_s;
  const double x_m = kBalloonX_m - balloon.radius_m() - gap_m - tip_ahead_m;
  Scenario scenario = testing::HoveringUav({x_m, kBalloonY_m + north_m, kBalloonHeight_m});
  scenario.balloons.push_back(balloon);
  return scenario;
}

// Flies east at speed_m_s (after a second to settle) until the body has covered `distance_m`.
// Returns the largest eastward displacement of the balloon's centre seen on the way.
double FlyEast(World& world, double speed_m_s, double distance_m) {
  world.StepFor(1.0);
  const double x0_m = world.true_state(0).p_WB.x();
  VelocityCommand command;
  command.v = Eigen::Vector3d(speed_m_s, 0, 0);
  world.SetCommand(0, command);
  double pushed_m = 0.0;
  while (world.true_state(0).p_WB.x() < x0_m + distance_m && world.time_s() < 60.0) {
    world.Step();
    pushed_m = std::max(pushed_m, world.balloon(0).p_WT().x() - kBalloonX_m);
  }
  return pushed_m;
}

TEST(SpikePop, ATipFasterThanThePopSpeedPops) {
  // given a pop speed of 0.4 m/s and the tip 0.5 m short, flying in at 0.8 m/s pops.
  World world(TipBeforeTheBalloon(0.5, 0.0, 0.4));
  FlyEast(world, 0.8, 0.9);
  EXPECT_EQ(Count(world, SimEvent::Kind::kPop), 1);
  EXPECT_TRUE(world.balloon(0).popped());
  EXPECT_EQ(Count(world, SimEvent::Kind::kCrash), 0);
}

TEST(SpikePop, ATipSlowerThanThePopSpeedPushesTheBalloonOnItsPole) {
  // given the same balloon, creeping in at 0.2 m/s (half the pop speed) for 0.9 m: the tip
  // meets the skin after 0.5 m and pushes the balloon about 0.4 m east, without a pop.
  World world(TipBeforeTheBalloon(0.5, 0.0, 0.4));
  const double pushed_m = FlyEast(world, 0.2, 0.9);
  EXPECT_EQ(Count(world, SimEvent::Kind::kPop), 0);
  EXPECT_FALSE(world.balloon(0).popped());
  EXPECT_EQ(Count(world, SimEvent::Kind::kCrash), 0);
  EXPECT_GT(pushed_m, 0.25);
}

TEST(SpikePop, ThePopSpeedIsTheBalloonsOwn) {
  // A balloon with a higher pop speed survives the approach that popped the other.
  World world(TipBeforeTheBalloon(0.5, 0.0, 1.5));
  const double pushed_m = FlyEast(world, 0.8, 0.9);
  EXPECT_EQ(Count(world, SimEvent::Kind::kPop), 0);
  EXPECT_GT(pushed_m, 0.25);
}

TEST(SpikePop, TheShaftSweepingSidewaysPushesAndDoesNotPop) {
  // given a UAV whose spike's middle is under the balloon's x, 1.5 m south of it, flying
  // north at 1 m/s: the shaft meets the balloon side-on (the tip is past it, the box short).
  const MultirotorParams airframe;
  const double middle_ahead_m = airframe.spike_base_B.x() + 0.5 * airframe.spike_length_m;
  BalloonSpec balloon;
  balloon.p_W_base = {kBalloonX_m, kBalloonY_m};
  balloon.height_m = kBalloonHeight_m;
  Scenario scenario =
      testing::HoveringUav({kBalloonX_m - middle_ahead_m, kBalloonY_m - 1.5, kBalloonHeight_m});
  scenario.balloons.push_back(balloon);
  World world(scenario);
  world.StepFor(1.0);
  VelocityCommand north;
  north.v = Eigen::Vector3d(0, 1.0, 0);
  world.SetCommand(0, north);
  double pushed_m = 0.0;
  // Until the body is level with the balloon's foot: the shaft has swept through it.
  while (world.true_state(0).p_WB.y() < kBalloonY_m && world.time_s() < 20.0) {
    world.Step();
    pushed_m = std::max(pushed_m, world.balloon(0).p_WT().y() - kBalloonY_m);
  }
  EXPECT_EQ(Count(world, SimEvent::Kind::kPop), 0);
  EXPECT_EQ(Count(world, SimEvent::Kind::kCrash), 0);
  EXPECT_GT(pushed_m, 0.05);
}

TEST(SpikePop, TheAirframeMeetingABalloonPushesItAndIsNoCrash) {
  // given a UAV flying at 1 m/s straight at a balloon 1 m below its spike: the box (0.3 m
  // below the body, 1.5 m long) meets the skin, pushes, and the spike passes over.
  BalloonSpec balloon;
  balloon.p_W_base = {kBalloonX_m, kBalloonY_m};
  balloon.height_m = kBalloonHeight_m;
  Scenario scenario = testing::HoveringUav({kBalloonX_m - 3.5, kBalloonY_m, 3.45});
  scenario.balloons.push_back(balloon);
  World world(scenario);
  const double pushed_m = FlyEast(world, 1.0, 3.0);
  EXPECT_EQ(Count(world, SimEvent::Kind::kPop), 0);
  EXPECT_GT(pushed_m, 0.05);
}

}  // namespace
}  // namespace talon::sim
