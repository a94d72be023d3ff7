#include "sim/gnss_receiver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/seeding.hpp"

namespace talon::sim {
namespace {

// A receiver with only its bias walk: fix minus truth is the bias.
GnssParams WalkOnly(double q_m_sqrt_s) {
  GnssParams params;
  params.horizontal_noise_std_m = 0.0;
  params.vertical_noise_std_m = 0.0;
  params.velocity_noise_std_m_s = 0.0;
  params.bias_std_m = 0.0;
  params.bias_random_walk_m_sqrt_s = q_m_sqrt_s;
  return params;
}

TEST(GnssReceiver, BiasRandomWalkVarianceGrowsAsQTimesT) {
  // given 1000 receivers (seeds), each bias axis a walk with q = 0.03^2 m^2/s from zero,
  // fixed at 10 Hz on a vehicle at rest
  const GnssParams params = WalkOnly(0.03);
  const double q = params.bias_random_walk_m_sqrt_s * params.bias_random_walk_m_sqrt_s;
  const int seeds = 1000;
  const double t1_s = 100.0, t2_s = 400.0;
  double sum2_t1 = 0.0, sum2_t2 = 0.0;
  const MultirotorState truth;
  for (int seed = 0; seed < seeds; ++seed) {
    GnssReceiver receiver(params, MakeNoiseSource(seed, "gnss"));
    for (int k = 0; k <= static_cast<int>(t2_s * params.rate_hz); ++k) {
      const double t_s = k / params.rate_hz;
      const GnssFix fix = receiver.Measure(truth, t_s);
      if (std::abs(t_s - t1_s) < 1e-9) sum2_t1 += fix.p_WB.squaredNorm();
      if (std::abs(t_s - t2_s) < 1e-9) sum2_t2 += fix.p_WB.squaredNorm();
    }
  }
  // then the sample variance (3 independent axes per seed, mean known to be zero) is q * t:
  // with n = 3000 samples its relative std is sqrt(2 / n) = 2.6 %, so 4 sigma is 10 %
  const double n = 3.0 * seeds;
  EXPECT_NEAR(sum2_t1 / n / (q * t1_s), 1.0, 0.10);
  EXPECT_NEAR(sum2_t2 / n / (q * t2_s), 1.0, 0.10);
}

TEST(GnssReceiver, WhiteNoiseHasItsStatedSpreadAndAFaultScalesIt) {
  GnssParams params = WalkOnly(0.0);
  params.horizontal_noise_std_m = 0.3;
  params.vertical_noise_std_m = 0.5;
  params.velocity_noise_std_m_s = 0.05;
  GnssReceiver receiver(params, MakeNoiseSource(7, "gnss"));
  const MultirotorState truth;
  const int fixes = 20000;
  Eigen::Vector3d sum2_p = Eigen::Vector3d::Zero();
  double sum2_v = 0.0;
  for (int k = 0; k < fixes; ++k) {
    const GnssFix fix = receiver.Measure(truth, k * 0.1);
    sum2_p += fix.p_WB.cwiseAbs2();
    sum2_v += fix.v_WB.x() * fix.v_WB.x();
  }
  // 20000 independent samples: the std's relative error is 0.5 %; 3 % is six sigma
  EXPECT_NEAR(std::sqrt(sum2_p.x() / fixes) / 0.3, 1.0, 0.03);
  EXPECT_NEAR(std::sqrt(sum2_p.z() / fixes) / 0.5, 1.0, 0.03);
  EXPECT_NEAR(std::sqrt(sum2_v / fixes) / 0.05, 1.0, 0.03);
  receiver.SetNoiseScale(10.0);
  double sum2_scaled = 0.0;
  for (int k = 0; k < fixes; ++k) {
    const GnssFix fix = receiver.Measure(truth, 2000.0 + k * 0.1);
    sum2_scaled += fix.p_WB.x() * fix.p_WB.x();
  }
  EXPECT_NEAR(std::sqrt(sum2_scaled / fixes) / 3.0, 1.0, 0.03);
}

}  // namespace
}  // namespace talon::sim
