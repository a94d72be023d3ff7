#include "sim/multirotor.hpp"

#include <gtest/gtest.h>

#include "sim/world.hpp"
#include "test_scenarios.hpp"

namespace talon::sim {
namespace {

constexpr double kG = 9.81;

TEST(Multirotor, FallsFreelyWithMotorsOffAndNoDrag) {
  // given a vehicle with still rotors and no drag, alone in an ODE world with gravity
  dInitODE2(0);
  dWorldID world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, -kG);
  MultirotorParams params;
  params.drag_coefficient = 0.0;
  params.rotor_drag_Ns_per_m = 0.0;
  const double z0_m = 100.0;
  const double dt_s = 0.002;
  double max_continuous_error_m = 0.0;
  {
    Multirotor vehicle(world, params, Eigen::Vector3d(0, 0, z0_m), 0.0, false);
    // when it falls for 3 s
    const int steps = 1500;
    for (int n = 1; n <= steps; ++n) {
      vehicle.ApplyForces(Eigen::Vector3d::Zero(), 1.225, dt_s);
      dWorldStep(world, dt_s);
      vehicle.ReadState();
      const double t = n * dt_s;
      // then velocity is -g t exactly, and position follows semi-implicit Euler's closed form
      // z_n = z0 - g t (t + dt) / 2, within g t dt / 2 of the continuous z0 - g t^2 / 2
      ASSERT_NEAR(vehicle.state().v_WB.z(), -kG * t, 1e-9);
      ASSERT_NEAR(vehicle.state().p_WB.z(), z0_m - 0.5 * kG * t * (t + dt_s), 1e-9);
      max_continuous_error_m = std::max(
          max_continuous_error_m, std::abs(vehicle.state().p_WB.z() - (z0_m - 0.5 * kG * t * t)));
      ASSERT_NEAR(vehicle.state().p_WB.x(), 0.0, 1e-12);
    }
  }
  EXPECT_LE(max_continuous_error_m, 0.5 * kG * 3.0 * dt_s + 1e-9);
  dWorldDestroy(world);
}

TEST(Multirotor, HoverThrustEqualsWeight) {
  // given an M600 hovering at 10 m in still air with a zero velocity command, flying on
  // error-free navigation (its errors would move it: see navigation_filter_test)
  Scenario scenario = testing::HoveringUav({50, 20, 10});
  scenario.uavs.front().estimator = testing::PerfectNavigation();
  World world(scenario);
  // when it has settled
  world.StepFor(15.0);
  // then its rotors give exactly its weight, and it stays put
  const MultirotorParams& params = world.multirotor(0).params();
  EXPECT_NEAR(world.multirotor(0).TotalThrust_N() / (params.mass_kg * kG), 1.0, 1e-3);
  EXPECT_NEAR(world.true_state(0).p_WB.z(), 10.0, 0.05);
  EXPECT_NEAR(world.true_state(0).v_WB.norm(), 0.0, 1e-3);
  // and each rotor turns at sqrt(m g / (n kF))
  const double hover_rad_s = std::sqrt(
      params.mass_kg * kG / (params.rotor_count * params.thrust_coefficient_N_s2_per_rad2));
  for (const double omega : world.true_state(0).rotor_speed_rad_s) {
    EXPECT_NEAR(omega / hover_rad_s, 1.0, 2e-3);
  }
}

TEST(Multirotor, RotorSpeedFollowsCommandWithFirstOrderLag) {
  dInitODE2(0);
  dWorldID world = dWorldCreate();
  MultirotorParams params;
  {
    Multirotor vehicle(world, params, Eigen::Vector3d(0, 0, 10), 0.0, false);
    vehicle.SetRotorSpeedCommands(std::vector<double>(6, 400.0));
    const double dt_s = 0.001;
    const double tau_s = params.motor_time_constant_s;
    // after one time constant the speed reaches 1 - 1/e of the step
    for (int n = 0; n < static_cast<int>(std::lround(tau_s / dt_s)); ++n) {
      vehicle.ApplyForces(Eigen::Vector3d::Zero(), 1.225, dt_s);
    }
    EXPECT_NEAR(vehicle.state().rotor_speed_rad_s[0], 400.0 * (1.0 - std::exp(-1.0)), 1e-6);
  }
  dWorldDestroy(world);
}

}  // namespace
}  // namespace talon::sim
