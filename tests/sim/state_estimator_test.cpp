#include "sim/state_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "sim/seeding.hpp"
#include "sim/world.hpp"
#include "test_scenarios.hpp"

namespace talon::sim {
namespace {

constexpr double kStep_s = 0.002;

// Level, flying at a steady 2 m/s east and turning at a steady 0.4 rad/s.
MultirotorState SteadyTurn(double time_s) {
  MultirotorState truth;
  truth.p_WB = Eigen::Vector3d(10.0 + 2.0 * time_s, 5.0, 8.0);
  truth.v_WB = Eigen::Vector3d(2.0, 0.0, 0.0);
  truth.q_WB = Eigen::AngleAxisd(0.4 * time_s, Eigen::Vector3d::UnitZ());
  truth.w_WB_B = Eigen::Vector3d(0.0, 0.0, 0.4);
  return truth;
}

TEST(StateEstimator, PublishedPoseLagsByTheLatencyAndIsStampedWithTheTimeItDescribes) {
  // given a 50 Hz estimate delivered 30 ms late, of a vehicle in a steady turn
  EstimatorParams params = testing::PerfectNavigation();
  params.rate_hz = 50.0;
  params.latency_s = 0.03;
  StateEstimator estimator(params, MakeNoiseSource(1, "gnss"), MakeNoiseSource(1, "imu"));
  for (int n = 0; n <= 1000; ++n) {
    const double t_s = n * kStep_s;
    estimator.Update(SteadyTurn(t_s), t_s);
    // then at time t the newest estimate describes the latest k / 50 s with k / 50 + 0.03 <= t
    // (before the first arrives, the filter's first estimate, of time 0)
    const double describes_s =
        t_s < params.latency_s ? 0.0 : std::floor((t_s - params.latency_s) * 50.0 + 1e-6) / 50.0;
    const EstimatedState& e = estimator.estimate();
    ASSERT_NEAR(e.time_s, describes_s, 1e-9) << "at t = " << t_s;
    EXPECT_NEAR((e.p_WB - SteadyTurn(describes_s).p_WB).norm(), 0.0, 1e-6);
    EXPECT_NEAR(std::remainder(e.Yaw_rad() - 0.4 * describes_s, 2 * M_PI), 0.0, 1e-6);
  }
  // and at t = 2 s the newest is the one of 1.96 s (1.98 s arrives at 2.01 s)
  EXPECT_NEAR(estimator.estimate().time_s, 1.96, 1e-9);
}

TEST(StateEstimator, EstimateAtInterpolatesBetweenStepsAndClampsToItsHistory) {
  EstimatorParams params = testing::PerfectNavigation();
  StateEstimator estimator(params, MakeNoiseSource(2, "gnss"), MakeNoiseSource(2, "imu"));
  for (int n = 0; n <= 1500; ++n)
    estimator.Update(SteadyTurn(n * kStep_s), n * kStep_s);
  // between two steps, position is the linear and attitude the spherical interpolation,
  // which for a steady turn is the truth
  const double between_s = 2.9 + 0.3 * kStep_s;
  const EstimatedState e = estimator.EstimateAt(between_s);
  EXPECT_DOUBLE_EQ(e.time_s, between_s);
  EXPECT_NEAR((e.p_WB - SteadyTurn(between_s).p_WB).norm(), 0.0, 1e-6);
  EXPECT_NEAR(e.Yaw_rad(), std::remainder(0.4 * between_s, 2 * M_PI), 1e-6);
  // later than the newest: the newest; older than the history: the oldest kept
  EXPECT_DOUBLE_EQ(estimator.EstimateAt(10.0).time_s, 3.0);
  const double oldest_s = 3.0 - StateEstimator::kHistory_s - params.latency_s;
  EXPECT_NEAR(estimator.EstimateAt(0.0).time_s, oldest_s, kStep_s + 1e-9);
}

TEST(StateEstimator, DegradedGnssDegradesTheEstimate) {
  EstimatorParams params;
  const MultirotorState truth;
  StateEstimator estimator(params, MakeNoiseSource(1, "gnss"), MakeNoiseSource(1, "imu"));
  double sum2_before = 0.0, sum2_after = 0.0;
  int n = 0;
  for (; n * kStep_s < 100.0; ++n) {
    estimator.Update(truth, n * kStep_s);
    if (n * kStep_s > 50.0) sum2_before += estimator.flight_estimate().p_WB.squaredNorm();
  }
  estimator.SetGnssNoiseScale(10.0);
  for (; n * kStep_s < 200.0; ++n) {
    estimator.Update(truth, n * kStep_s);
    if (n * kStep_s > 150.0) sum2_after += estimator.flight_estimate().p_WB.squaredNorm();
  }
  // the error is ten times the GNSS's: its bias moves the estimate with it
  EXPECT_GT(std::sqrt(sum2_after / sum2_before), 5.0);
}

TEST(StateEstimator, WorldGivesTheMissionAnEstimateNotTheTruth) {
  World world(testing::HoveringUav({30, 20, 10}));
  world.StepFor(1.0);
  const EstimatedState& estimate = world.estimated_state(0);
  const MultirotorState& truth = world.true_state(0);
  const double error_m = (estimate.p_WB - truth.p_WB).norm();
  EXPECT_GT(error_m, 1e-3);
  EXPECT_LT(error_m, 5.0);
  // at 1.0 s the newest estimate, 30 ms late at 50 Hz, describes 0.96 s
  EXPECT_NEAR(estimate.time_s, 0.96, 1e-9);
}

}  // namespace
}  // namespace talon::sim
