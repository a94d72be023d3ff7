#include "sim/navigation_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "sim/seeding.hpp"
#include "sim/state_estimator.hpp"
#include "sim/world.hpp"
#include "test_scenarios.hpp"

namespace talon::sim {
namespace {

constexpr double kStep_s = 0.002;
constexpr double kGravity_m_s2 = 9.81;

// The rotation vector of R_WB_estimated * R_WB_true^T (world axes).
Eigen::Vector3d AttitudeError_W(const Eigen::Quaterniond& q_estimated,
                                const Eigen::Quaterniond& q_true) {
  const Eigen::AngleAxisd error(q_estimated * q_true.conjugate());
  return error.angle() * error.axis();
}

// An M600 hovering far from any net, its navigation otherwise perfect, its accelerometer's
// bias drawn with this std and held for the whole flight.
Scenario HoverWithAConstantAccelerometerBias(double accel_bias_std_m_s2) {
  Scenario scenario = testing::HoveringUav({500, 500, 10});
  scenario.arena.length_m = 1000.0;
  scenario.arena.width_m = 1000.0;
  EstimatorParams& params = scenario.uavs.front().estimator;
  params = testing::PerfectNavigation();
  params.imu.accel_bias_std_m_s2 = accel_bias_std_m_s2;
  params.imu.bias_correlation_s = 1e9;
  return scenario;
}

TEST(NavigationFilter, VerticalErrorIsTheRiccatiSolutionWithTheBiasState) {
  // given a vehicle at rest, an accelerometer with white noise s per 2 ms sample and no bias,
  // a 10 Hz GNSS with white noise, and a filter told exactly these noises (its bias held
  // still). On the vertical axis the attitude error enters only at second order, so the
  // model is exact there.
  EstimatorParams params = testing::PerfectNavigation();
  params.imu.accel_noise_std_m_s2 = 0.05;
  params.filter.accel_noise_std_m_s2 = 0.05;
  params.filter.vertical_accel_bias_walk_m_s2_sqrt_s = 0.0;
  params.gnss.vertical_noise_std_m = 0.5;
  params.gnss.velocity_noise_std_m_s = 0.05;
  StateEstimator estimator(params, MakeNoiseSource(3, "gnss"), MakeNoiseSource(3, "imu"));
  const MultirotorState truth;
  const int steps_per_fix = 50;
  const double settle_s = 50.0, run_s = 4000.0;
  double sum2_p = 0.0, sum2_v = 0.0;
  int samples = 0, fixes = 0;
  for (int n = 0; n * kStep_s <= run_s + 1e-9; ++n) {
    estimator.Update(truth, n * kStep_s);
    if (n % steps_per_fix != 0) continue;
    if (n > 0) ++fixes;
    if (n * kStep_s < settle_s) continue;
    const EstimatedState& e = estimator.flight_estimate();
    sum2_p += e.p_WB.z() * e.p_WB.z();
    sum2_v += e.v_WB.z() * e.v_WB.z();
    ++samples;
  }
  // then the error just after each fix has the posterior covariance P of the discrete
  // Riccati recursion over one fix interval T = N dt, on x = [p, v, b]:
  //   prior      M = F P F^T + Q,  F = [1 T -T^2/2; 0 1 -T; 0 0 1],
  //   posterior  P = M - M H^T (H M H^T + R)^-1 H M,  H = [I 0],  R = diag(0.5^2, 0.05^2),
  // from P0 = diag(R, prior^2) at the first fix, where Q sums the accelerometer's N white
  // samples w_k through the per-sample model x' = [1 dt; 0 1] x + [dt^2/2; dt] w: sample k
  // reaches the end of the interval as [dt^2 (m + 1/2); dt] w_k with m = N - 1 - k, and
  // sum (m + 1/2)^2 = N^3/3 - N/12, sum (m + 1/2) = N^2/2, so its [p, v] block is
  // s^2 dt [T^3/3 - T dt^2/12, T^2/2; T^2/2, T] (the bias takes no noise).
  const double s = params.imu.accel_noise_std_m_s2, dt = kStep_s;
  const double T = steps_per_fix * dt;
  Eigen::Matrix3d F = Eigen::Matrix3d::Zero(), Q = Eigen::Matrix3d::Zero(), P;
  F << 1.0, T, -0.5 * T * T, 0.0, 1.0, -T, 0.0, 0.0, 1.0;
  Q.topLeftCorner<2, 2>() << T * T * T / 3.0 - T * dt * dt / 12.0, T * T / 2.0, T * T / 2.0, T;
  Q *= s * s * dt;
  Eigen::Matrix2d R;
  R << 0.25, 0.0, 0.0, 0.0025;
  const double prior = params.filter.vertical_accel_bias_std_m_s2;
  P = Eigen::Vector3d(0.25, 0.0025, prior * prior).asDiagonal();
  for (int k = 0; k < fixes; ++k) {
    const Eigen::Matrix3d M = F * P * F.transpose() + Q;
    const Eigen::Matrix<double, 3, 2> MHt = M.leftCols<2>();
    P = M - MHt * (M.topLeftCorner<2, 2>() + R).inverse() * MHt.transpose();
  }
  const double measured_p = sum2_p / samples, measured_v = sum2_v / samples;
  std::printf("vertical error variance: p %.3e (Riccati %.3e), v %.3e (Riccati %.3e)\n", measured_p,
              P(0, 0), measured_v, P(1, 1));
  // The errors are correlated over a few seconds: 39500 fixes make about 1000 independent
  // samples, a relative std of the variance of about 4.5 %; 15 % is over three sigma.
  EXPECT_NEAR(measured_p / P(0, 0), 1.0, 0.15);
  EXPECT_NEAR(measured_v / P(1, 1), 1.0, 0.15);
  // and the filter's own covariance after the last fix is that recursion's
  const Eigen::Matrix3d& V = estimator.filter().vertical_covariance();
  EXPECT_NEAR(V(0, 0) / P(0, 0), 1.0, 1e-6);
  EXPECT_NEAR(V(1, 1) / P(1, 1), 1.0, 1e-6);
  EXPECT_NEAR(V(2, 2) / P(2, 2), 1.0, 1e-6);
  EXPECT_NEAR(V(1, 2) / P(1, 2), 1.0, 1e-6);
}

TEST(NavigationFilter, AttitudeSettlesAtTheErrorItsBiasesLeave) {
  // given a level vehicle at rest whose accelerometer, gyro and compass have constant biases
  // and no noise, and a perfect GNSS
  EstimatorParams params = testing::PerfectNavigation();
  params.imu.accel_bias_std_m_s2 = 0.1;
  params.imu.gyro_bias_std_rad_s = 0.003;
  params.imu.compass_bias_std_rad = 0.02;
  params.imu.bias_correlation_s = 1e9;
  StateEstimator estimator(params, MakeNoiseSource(5, "gnss"), MakeNoiseSource(5, "imu"));
  const MultirotorState truth;
  // The same IMU, measured once: its first sample minus the truth is its biases.
  const ImuSample biases = Imu(params.imu, MakeNoiseSource(5, "imu")).Measure(truth, 0.0);
  const Eigen::Vector3d b_a = biases.f_B - Eigen::Vector3d(0, 0, kGravity_m_s2);
  const Eigen::Vector3d& b_g = biases.w_WB_B;
  ASSERT_GT(b_a.head<2>().norm(), 0.03) << "the seed should give a bias worth testing";
  for (int n = 0; n * kStep_s <= 150.0; ++n)
    estimator.Update(truth, n * kStep_s);
  // then, at steady state, the integral has learnt the gyro bias and R_WB_est (g z + b_a)
  // lines up with z: tilt error phi_x = b_a,y / g, phi_y = -b_a,x / g; the heading is off by
  // the compass bias. (150 s is 15 time constants of the slower, yaw, loop.)
  const Eigen::Vector3d want(b_a.y() / kGravity_m_s2, -b_a.x() / kGravity_m_s2, biases.yaw_rad);
  const Eigen::Vector3d got = AttitudeError_W(estimator.flight_estimate().q_WB, truth.q_WB);
  // Small-angle algebra: the neglected terms are products of errors (a few percent).
  const double tolerance = 0.05 * want.head<2>().norm();
  EXPECT_NEAR(got.x(), want.x(), tolerance);
  EXPECT_NEAR(got.y(), want.y(), tolerance);
  EXPECT_NEAR(got.z(), want.z(), 0.05 * std::abs(want.z()));
  EXPECT_NEAR((estimator.filter().gyro_bias_B() - b_g).norm(), 0.0, 0.02 * b_g.norm());
}

TEST(NavigationFilter, HoverWithATiltBiasStaysWithinTheFiltersOwnErrorAndDoesNotDrift) {
  // given an M600 commanded to hover (zero velocity) whose accelerometer has a large bias
  // (a tilt error of about a degree), flying on its filter with a noisy GNSS
  Scenario scenario = HoverWithAConstantAccelerometerBias(0.2);
  EstimatorParams& params = scenario.uavs.front().estimator;
  params.gnss.horizontal_noise_std_m = 0.15;
  params.gnss.velocity_noise_std_m_s = 0.05;
  World world(scenario);
  const Eigen::Vector3d b_a =
      Imu(params.imu, MakeNoiseSource(scenario.seed, "uav0/imu")).Measure({}, 0.0).f_B -
      Eigen::Vector3d(0, 0, kGravity_m_s2);
  ASSERT_GT(b_a.head<2>().norm(), 0.1) << "the seed should give a bias worth testing";
  world.StepFor(30.0);
  const Eigen::Vector3d p_start_W = world.true_state(0).p_WB;
  double sum2_p = 0.0, sum2_v = 0.0, claimed_p = 0.0, claimed_v = 0.0;
  Eigen::Vector2d tilt_error_sum = Eigen::Vector2d::Zero();
  int samples = 0;
  while (world.time_s() < 150.0) {
    world.Step();
    const EstimatedState& e = world.navigation(0).flight_estimate();
    const MultirotorState& truth = world.true_state(0);
    sum2_p += (e.p_WB - truth.p_WB).head<2>().squaredNorm() / 2.0;
    sum2_v += (e.v_WB - truth.v_WB).head<2>().squaredNorm() / 2.0;
    claimed_p += world.navigation(0).filter().covariance(0)(0, 0);
    claimed_v += world.navigation(0).filter().covariance(0)(1, 1);
    tilt_error_sum += AttitudeError_W(e.q_WB, truth.q_WB).head<2>();
    ++samples;
  }
  const Eigen::Vector2d tilt_error = tilt_error_sum / samples;
  const double drift_m = (world.true_state(0).p_WB - p_start_W).head<2>().norm();
  std::printf(
      "tilt bias hover: tilt error (%.4f, %.4f) rad (closed form (%.4f, %.4f)); "
      "position error rms %.3f m (filter says %.3f), velocity %.3f m/s (filter says %.3f); "
      "true drift over 120 s %.3f m\n",
      tilt_error.x(), tilt_error.y(), b_a.y() / kGravity_m_s2, -b_a.x() / kGravity_m_s2,
      std::sqrt(sum2_p / samples), std::sqrt(claimed_p / samples), std::sqrt(sum2_v / samples),
      std::sqrt(claimed_v / samples), drift_m);
  // then the attitude carries the tilt error the bias leaves (b_a / g, within a tenth),
  EXPECT_NEAR(tilt_error.x(), b_a.y() / kGravity_m_s2, 0.1 * b_a.norm() / kGravity_m_s2);
  EXPECT_NEAR(tilt_error.y(), -b_a.x() / kGravity_m_s2, 0.1 * b_a.norm() / kGravity_m_s2);
  // the position and velocity errors are about what the filter claims (within half again:
  // closed-loop motion and attitude errors are only roughly in its model),
  EXPECT_LE(std::sqrt(sum2_p / samples), 1.5 * std::sqrt(claimed_p / samples));
  EXPECT_LE(std::sqrt(sum2_v / samples), 1.5 * std::sqrt(claimed_v / samples));
  // and the vehicle does not run away: unaided, the bias would carry it b_a t^2 / 2 (over a
  // kilometre in 120 s); aided, it wanders only as the GNSS noise moves the estimate.
  EXPECT_LT(drift_m, 3.0 * std::sqrt(claimed_p / samples) + 0.5);
}

// Hovers an M600 (zero velocity commanded) whose accelerometer has a large vertical bias, on
// its filter with a noisy GNSS; the true height change from 30 s to 150 s and the bias the
// filter learnt. learn_bias false gives the filter no room to learn it.
struct VerticalHover {
  double b_z_m_s2 = 0.0;
  double learnt_m_s2 = 0.0;
  double drift_m = 0.0;
  double height_std_m = 0.0;  ///< The filter's own, after the last fix.
};

VerticalHover HoverWithAVerticalBias(bool learn_bias) {
  Scenario scenario = HoverWithAConstantAccelerometerBias(0.4);
  EstimatorParams& params = scenario.uavs.front().estimator;
  params.gnss.vertical_noise_std_m = 0.5;
  params.gnss.velocity_noise_std_m_s = 0.05;
  if (!learn_bias) {
    params.filter.vertical_accel_bias_std_m_s2 = 1e-4;
    params.filter.vertical_accel_bias_walk_m_s2_sqrt_s = 0.0;
  }
  World world(scenario);
  VerticalHover hover;
  // The attitude filter levels itself on the biased specific force, so what it reads as up
  // is f_B's direction and the bias along its world z is |f_B| - g.
  hover.b_z_m_s2 =
      Imu(params.imu, MakeNoiseSource(scenario.seed, "uav0/imu")).Measure({}, 0.0).f_B.norm() -
      kGravity_m_s2;
  world.StepFor(30.0);
  const double z_start_m = world.true_state(0).p_WB.z();
  world.StepFor(120.0);
  hover.drift_m = world.true_state(0).p_WB.z() - z_start_m;
  hover.learnt_m_s2 = world.navigation(0).filter().vertical_accel_bias_m_s2();
  hover.height_std_m = std::sqrt(world.navigation(0).filter().covariance(2)(0, 0));
  return hover;
}

TEST(NavigationFilter, HoverWithAVerticalAccelerometerBiasLearnsItAndHoldsItsHeight) {
  const VerticalHover learnt = HoverWithAVerticalBias(true);
  const VerticalHover unlearnt = HoverWithAVerticalBias(false);
  std::printf(
      "vertical bias %.3f m/s^2, learnt %.3f; height change over 120 s %.2f m (%.2f m "
      "unlearnt)\n",
      learnt.b_z_m_s2, learnt.learnt_m_s2, learnt.drift_m, unlearnt.drift_m);
  ASSERT_GT(std::abs(learnt.b_z_m_s2), 0.1) << "the seed should give a bias worth testing";
  // then the filter learns that bias (within 5 %), so the climb-rate estimate is unbiased
  // and the height wanders only as the GNSS noise moves the estimate (as the horizontal
  // hover test bounds it: three of the filter's own std and half a metre),
  EXPECT_NEAR(learnt.learnt_m_s2, learnt.b_z_m_s2, 0.05 * std::abs(learnt.b_z_m_s2));
  EXPECT_LT(std::abs(learnt.drift_m), 3.0 * learnt.height_std_m + 0.5);
  // while a filter that may not learn it leaves a steady climb-rate error: a metre or more.
  EXPECT_GT(std::abs(unlearnt.drift_m), 1.0);
}

}  // namespace
}  // namespace talon::sim
