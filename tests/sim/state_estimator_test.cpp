#include "sim/state_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/seeding.hpp"
#include "sim/world.hpp"
#include "test_scenarios.hpp"

namespace talon::sim {
namespace {

TEST(StateEstimator, ErrorsHaveTheConfiguredSpreadAndDifferFromTruth) {
  // given a vehicle at rest at the origin, estimated for many independent runs
  MultirotorState truth;
  EstimatorParams params;
  double sum2_horizontal = 0.0, sum2_yaw = 0.0;
  const int runs = 4000;
  for (int run = 0; run < runs; ++run) {
    StateEstimator estimator(params, MakeNoiseSource(run, "gnss"), MakeNoiseSource(run, "imu"));
    estimator.Update(truth, 0.0);
    const EstimatedState& e = estimator.estimate();
    sum2_horizontal += e.p_WB.x() * e.p_WB.x();
    sum2_yaw += e.Yaw_rad() * e.Yaw_rad();
  }
  // then the position error's std is sqrt(noise^2 + bias^2) and yaw's is the compass bias
  const double want_m = std::hypot(params.gnss_horizontal_noise_std_m, params.gnss_bias_std_m);
  EXPECT_NEAR(std::sqrt(sum2_horizontal / runs) / want_m, 1.0, 0.05);
  const double want_yaw = std::hypot(params.yaw_bias_std_rad, params.attitude_noise_std_rad);
  EXPECT_NEAR(std::sqrt(sum2_yaw / runs) / want_yaw, 1.0, 0.05);
}

TEST(StateEstimator, UpdatesAtItsRateAndDegradesOnCommand) {
  MultirotorState truth;
  EstimatorParams params;
  params.rate_hz = 50.0;
  StateEstimator estimator(params, MakeNoiseSource(1, "gnss"), MakeNoiseSource(1, "imu"));
  estimator.Update(truth, 0.0);
  estimator.Update(truth, 0.01);
  EXPECT_DOUBLE_EQ(estimator.estimate().time_s, 0.0);
  estimator.Update(truth, 0.02);
  EXPECT_DOUBLE_EQ(estimator.estimate().time_s, 0.02);
  const double before_m = estimator.estimate().p_WB.norm();
  estimator.SetGnssNoiseScale(10.0);
  estimator.Update(truth, 0.04);
  EXPECT_GT(estimator.estimate().p_WB.norm(), 5.0 * before_m);
}

TEST(StateEstimator, WorldGivesTheMissionAnEstimateNotTheTruth) {
  World world(testing::HoveringUav({30, 20, 10}));
  world.StepFor(1.0);
  const EstimatedState& estimate = world.estimated_state(0);
  const MultirotorState& truth = world.true_state(0);
  const double error_m = (estimate.p_WB - truth.p_WB).norm();
  EXPECT_GT(error_m, 1e-3);
  EXPECT_LT(error_m, 5.0);
  EXPECT_NEAR(estimate.time_s, 1.0, 0.021);
}

}  // namespace
}  // namespace talon::sim
