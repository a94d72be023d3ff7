#include "control/safety/geofence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace talon::control {
namespace {

Geofence::Params ArenaFence() {
  Geofence::Params p;
  p.area = ConvexPolygon::Box({0, 0}, {100, 40});
  p.z_min_m = 0.5;
  p.z_max_m = 20.0;
  p.decel_max_m_s2 = 1.0;
  p.reaction_time_s = 0.1;
  return p;
}

VelocityCommand Velocity(double x, double y, double z) {
  VelocityCommand c;
  c.v_WB = {x, y, z};
  return c;
}

TEST(Geofence, MaxSpeedTowardIsTheBrakingDistanceWithReaction) {
  const Geofence fence(ArenaFence());
  // d = u * tau + u^2 / (2 a): with a = 1, tau = 0.1, u = 2 needs 0.2 + 2 = 2.2 m.
  EXPECT_NEAR(fence.MaxSpeedToward_m_s(2.2), 2.0, 1e-12);
  EXPECT_NEAR(fence.MaxSpeedToward_m_s(0.0), 0.0, 1e-15);
  EXPECT_NEAR(fence.MaxSpeedToward_m_s(-1.0), 0.0, 1e-15);
}

UavState At(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB) {
  UavState state;
  state.p_WB = p_WB;
  state.v_WB = v_WB;
  return state;
}

TEST(Geofence, LeavesCommandsFarFromWallsAlone) {
  const Geofence fence(ArenaFence());
  const auto result = fence.Filter(At({50, 20, 4}, {2, -1, 0.5}), Velocity(2, -1, 0.5), 0.1);
  EXPECT_FALSE(result.acted);
  EXPECT_TRUE(result.reason.empty());
  EXPECT_NEAR((result.command.v_WB - Eigen::Vector3d(2, -1, 0.5)).norm(), 0.0, 1e-15);
}

TEST(Geofence, SlowsToTheSpeedItCanStillStopFrom) {
  // given the vehicle 2.2 m from the east net flying east at 2 m/s, a = 1, tau = dt = 0.1 s
  const Geofence fence(ArenaFence());
  VelocityCommand command = Velocity(2, 0, 0);
  command.yaw_rate_rad_s = 0.3;
  // when it asks to keep going
  const auto result = fence.Filter(At({97.8, 20, 4}, {2, 0, 0}), command, 0.1);
  // then it gets the largest u whose stop fits after the step:
  // u * (0.1 + u / 2) <= 2.2 - 0.1 u, so u = -0.2 + sqrt(0.04 + 4.4)
  EXPECT_TRUE(result.acted);
  EXPECT_FALSE(result.outside);
  EXPECT_NEAR(result.command.v_WB.x(), -0.2 + std::sqrt(4.44), 1e-6);
  EXPECT_NEAR(result.command.v_WB.y(), 0.0, 1e-12);
  EXPECT_LE(result.command.v_WB.x(), -0.2 + std::sqrt(4.44));
  EXPECT_DOUBLE_EQ(result.command.yaw_rate_rad_s, 0.3);
  EXPECT_NE(result.reason.find("edge"), std::string::npos) << result.reason;
  // and moving away from the wall is never limited
  EXPECT_FALSE(fence.Filter(At({97.8, 20, 4}, {-1, 0, 0}), Velocity(-2, 0, 0), 0.1).acted);
}

TEST(Geofence, KeepsMostOfTheSpeedAlongTheWall) {
  const Geofence fence(ArenaFence());
  const auto result = fence.Filter(At({97.4, 20, 4}, {2, 1, 0}), Velocity(5, 1, 0), 0.1);
  EXPECT_TRUE(result.acted);
  EXPECT_LT(result.command.v_WB.x(), 2.0);
  EXPECT_GT(result.command.v_WB.y(), 0.95);
  const Eigen::Vector3d p_next = Eigen::Vector3d(97.4, 20, 4) + 0.1 * result.command.v_WB;
  EXPECT_TRUE(fence.IsSafe(p_next, result.command.v_WB));
}

TEST(Geofence, BrakesForFloorAndCeiling) {
  const Geofence fence(ArenaFence());
  const double u = -0.2 + std::sqrt(4.44);  // as for the east net above
  const auto down = fence.Filter(At({50, 20, 0.5 + 2.2}, {0, 0, -2}), Velocity(0, 0, -3), 0.1);
  EXPECT_NEAR(down.command.v_WB.z(), -u, 1e-6);
  EXPECT_NE(down.reason.find("floor"), std::string::npos) << down.reason;
  const auto up = fence.Filter(At({50, 20, 20.0 - 2.2}, {0, 0, 2}), Velocity(0, 0, 3), 0.1);
  EXPECT_NEAR(up.command.v_WB.z(), u, 1e-6);
  EXPECT_NE(up.reason.find("ceiling"), std::string::npos) << up.reason;
}

TEST(Geofence, OutsideItCommandsBackInward) {
  const Geofence fence(ArenaFence());
  const auto result = fence.Filter(At({101, -1, 4}, {0, 0, 0}), Velocity(1, 0, 0), 1.0);
  EXPECT_TRUE(result.outside);
  EXPECT_TRUE(result.acted);
  EXPECT_NEAR((result.command.v_WB - Eigen::Vector3d(-0.5, 0.5, 0)).norm(), 0.0, 1e-12);
  EXPECT_NE(result.reason.find("outside"), std::string::npos);
}

TEST(Geofence, RejectsNaNBadBandAndAltitudeOutside) {
  const Geofence fence(ArenaFence());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fence.Filter(At({nan, 0, 4}, {0, 0, 0}), Velocity(0, 0, 0), 0.1),
               std::invalid_argument);
  EXPECT_THROW(fence.Filter(At({50, 20, 4}, {0, 0, 0}), Velocity(0, nan, 0), 0.1),
               std::invalid_argument);
  EXPECT_THROW(fence.Filter(At({50, 20, 4}, {0, 0, 0}), Velocity(0, 0, 0), 0.0),
               std::invalid_argument);
  EXPECT_NO_THROW(fence.RequireAltitudeInside(4.0));
  try {
    fence.RequireAltitudeInside(25.0);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("outside the geofence band"), std::string::npos);
  }
  auto bad = ArenaFence();
  bad.z_max_m = bad.z_min_m;
  EXPECT_THROW(Geofence{bad}, std::invalid_argument);
  bad = ArenaFence();
  bad.decel_max_m_s2 = 0.0;
  EXPECT_THROW(Geofence{bad}, std::invalid_argument);
}

// The property: over many random seeded starts (safe: inside, able to stop inside) and random
// command sequences, a vehicle whose velocity moves toward the filtered command by at most
// decel_max * dt each period never leaves the fence, and stays able to stop inside.
void CheckNeverLeaves(const Geofence& fence, std::uint64_t seed, int runs, double dt_s) {
  std::mt19937_64 rng(seed);
  const Geofence::Params& p = fence.params();
  const Eigen::Vector2d ex = p.area.ExtentAlong(Eigen::Vector2d::UnitX());
  const Eigen::Vector2d ey = p.area.ExtentAlong(Eigen::Vector2d::UnitY());
  std::uniform_real_distribution<double> ux(ex[0], ex[1]);
  std::uniform_real_distribution<double> uy(ey[0], ey[1]);
  std::uniform_real_distribution<double> uz(p.z_min_m, p.z_max_m);
  std::uniform_real_distribution<double> speed(-6.0, 6.0);
  std::uniform_int_distribution<int> hold_steps(1, 40);
  std::bernoulli_distribution hug_wall(0.5);
  int acted = 0;
  for (int run = 0; run < runs; ++run) {
    // A random start inside, half of them within a few metres of a wall.
    Eigen::Vector3d p_WB(ux(rng), uy(rng), uz(rng));
    if (!p.area.Contains(p_WB.head<2>())) {
      --run;
      continue;
    }
    if (hug_wall(rng)) {
      const Eigen::Vector2d toward = (p_WB.head<2>() - p.area.Centroid_W()).normalized();
      while (p.area.SignedDistance_m(p_WB.head<2>()) > 3.0)
        p_WB.head<2>() += toward;
      if (!p.area.Contains(p_WB.head<2>())) p_WB.head<2>() -= toward;
    }
    // A random velocity, slowed until the vehicle can stop inside.
    Eigen::Vector3d v_WB(speed(rng), speed(rng), speed(rng));
    while (!fence.IsSafe(p_WB, v_WB))
      v_WB *= 0.8;
    VelocityCommand wanted;
    int hold = 0;
    for (int step = 0; step < 300; ++step) {
      if (hold-- <= 0) {
        wanted = Velocity(speed(rng), speed(rng), speed(rng));
        hold = hold_steps(rng);
      }
      UavState state;
      state.p_WB = p_WB;
      state.v_WB = v_WB;
      const auto result = fence.Filter(state, wanted, dt_s);
      ASSERT_FALSE(result.outside) << "seed " << seed << " run " << run << " step " << step;
      acted += result.acted ? 1 : 0;
      Eigen::Vector3d change = result.command.v_WB - v_WB;
      const double change_max = p.decel_max_m_s2 * dt_s;
      if (change.norm() > change_max) change *= change_max / change.norm();
      v_WB += change;
      p_WB += v_WB * dt_s;
      ASSERT_TRUE(fence.Contains(p_WB)) << "left the fence at (" << p_WB.transpose() << ") seed "
                                        << seed << " run " << run << " step " << step;
      ASSERT_TRUE(fence.IsSafe(p_WB, v_WB))
          << "cannot stop inside from (" << p_WB.transpose() << ") at (" << v_WB.transpose()
          << ") seed " << seed << " run " << run << " step " << step;
    }
  }
  // The test means something only if the filter had to act often.
  EXPECT_GT(acted, runs * 10);
}

TEST(Geofence, PropertyBoxNeverLeftUnderRandomCommands) {
  const Geofence fence(ArenaFence());
  CheckNeverLeaves(fence, 20200101, 1500, 0.1);
}

TEST(Geofence, PropertyAcuteTriangleNeverLeftUnderRandomCommands) {
  Geofence::Params params = ArenaFence();
  params.area = ConvexPolygon({{0, 0}, {60, 0}, {55, 12}});
  params.z_max_m = 8.0;
  params.decel_max_m_s2 = 2.0;
  params.reaction_time_s = 0.05;
  const Geofence fence(params);
  CheckNeverLeaves(fence, 7, 1500, 0.05);
}

TEST(Geofence, PropertyHoldsWithAFasterLoopAndNoReactionTime) {
  Geofence::Params params = ArenaFence();
  params.area = ConvexPolygon({{0, 0}, {30, -5}, {55, 10}, {50, 30}, {20, 38}, {-5, 15}});
  params.reaction_time_s = 1e-6;
  const Geofence fence(params);
  CheckNeverLeaves(fence, 99, 1000, 0.02);
}

}  // namespace
}  // namespace talon::control
