#include "sim/imu.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "sim/seeding.hpp"
#include "test_scenarios.hpp"

namespace talon::sim {
namespace {

ImuParams Perfect() {
  return testing::PerfectNavigation().imu;
}

TEST(Imu, AtRestTiltedItReadsGravityInTheBodyFrame) {
  // given a vehicle at rest, rolled 0.3 rad and headed 1 rad
  MultirotorState truth;
  truth.q_WB = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()) *
               Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX());
  Imu imu(Perfect(), MakeNoiseSource(1, "imu"));
  imu.Measure(truth, 0.0);
  const ImuSample sample = imu.Measure(truth, 0.002);
  // then f_B = R_BW * (0, 0, g): (0, g sin 0.3, g cos 0.3), and the compass reads the heading
  EXPECT_NEAR(sample.f_B.x(), 0.0, 1e-12);
  EXPECT_NEAR(sample.f_B.y(), 9.81 * std::sin(0.3), 1e-12);
  EXPECT_NEAR(sample.f_B.z(), 9.81 * std::cos(0.3), 1e-12);
  EXPECT_NEAR(sample.yaw_rad, 1.0, 1e-12);
}

TEST(Imu, InFreeFallItReadsNoSpecificForce) {
  MultirotorState truth;
  Imu imu(Perfect(), MakeNoiseSource(1, "imu"));
  imu.Measure(truth, 0.0);
  truth.v_WB.z() = -9.81 * 0.002;
  EXPECT_NEAR(imu.Measure(truth, 0.002).f_B.norm(), 0.0, 1e-12);
}

TEST(Imu, BiasesHaveTheirStatedSpread) {
  // given many IMUs (seeds) at rest without white noise, the first sample minus the truth is
  // the bias, drawn from its stationary distribution
  ImuParams params = Perfect();
  params.accel_bias_std_m_s2 = 0.05;
  params.gyro_bias_std_rad_s = 0.002;
  const MultirotorState truth;
  const int seeds = 4000;
  double sum2_accel = 0.0, sum2_gyro = 0.0;
  for (int seed = 0; seed < seeds; ++seed) {
    Imu imu(params, MakeNoiseSource(seed, "imu"));
    const ImuSample sample = imu.Measure(truth, 0.0);
    sum2_accel += sample.f_B.x() * sample.f_B.x();
    sum2_gyro += sample.w_WB_B.y() * sample.w_WB_B.y();
  }
  // 4000 samples: the std's relative error is 1.1 %; 5 % is over four sigma
  EXPECT_NEAR(std::sqrt(sum2_accel / seeds) / 0.05, 1.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum2_gyro / seeds) / 0.002, 1.0, 0.05);
}

}  // namespace
}  // namespace talon::sim
