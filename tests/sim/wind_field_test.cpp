#include "sim/wind_field.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/seeding.hpp"

namespace talon::sim {
namespace {

TEST(WindField, GustsRealiseTheConfiguredStandardDeviation) {
  // given 3 m/s wind with 1.2 m/s gusts (0.6 m/s vertical), 30 m length scale: T = 10 s
  WindParams params;
  params.mean_speed_m_s = 3.0;
  params.direction_rad = 0.7;
  params.gust_std_m_s = 1.2;
  params.vertical_gust_std_m_s = 0.6;
  params.gust_length_m = 30.0;
  WindField wind(params, MakeNoiseSource(7, "wind"));
  // when sampled at the physics step for 20000 s (2000 correlation times)
  const double dt_s = 0.002;
  const int steps = 10'000'000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_total = Eigen::Vector3d::Zero();
  for (int n = 0; n < steps; ++n) {
    wind.Step(dt_s);
    sum_total += wind.v_W();
    const Eigen::Vector3d g = wind.gust_W();
    sum += g;
    sum2 += g.cwiseProduct(g);
  }
  const Eigen::Vector3d mean = sum / steps;
  const Eigen::Vector3d std_dev = (sum2 / steps - mean.cwiseProduct(mean)).cwiseSqrt();
  // then each horizontal component's std is the configured one (within 5 %: about 3 sigma of
  // the estimate with 2000 independent samples), not a fraction of it
  const double horizontal =
      std::sqrt(0.5 * (std_dev.x() * std_dev.x() + std_dev.y() * std_dev.y()));
  std::printf("gust std: horizontal %.4f (want 1.2), vertical %.4f (want 0.6)\n", horizontal,
              std_dev.z());
  EXPECT_NEAR(horizontal / 1.2, 1.0, 0.05);
  EXPECT_NEAR(std_dev.z() / 0.6, 1.0, 0.05);
  // and the gusts average out, leaving the mean wind
  EXPECT_NEAR(mean.norm(), 0.0, 0.1);
  const Eigen::Vector3d mean_W(3.0 * std::cos(0.7), 3.0 * std::sin(0.7), 0.0);
  EXPECT_NEAR((sum_total / steps - mean_W).norm(), 0.0, 0.1);
}

TEST(WindField, StandardDeviationDoesNotDependOnTheStep) {
  // The classic bug scales the noise by dt: halving the step would then change the std.
  WindParams params;
  params.mean_speed_m_s = 5.0;
  params.gust_std_m_s = 1.0;
  params.gust_length_m = 10.0;
  for (const double dt_s : {0.001, 0.004, 0.05}) {
    WindField wind(params, MakeNoiseSource(3, "wind"));
    const int steps = static_cast<int>(4000.0 / dt_s);
    double sum2 = 0.0;
    for (int n = 0; n < steps; ++n) {
      wind.Step(dt_s);
      sum2 += wind.gust_W().x() * wind.gust_W().x();
    }
    EXPECT_NEAR(std::sqrt(sum2 / steps), 1.0, 0.07) << "dt " << dt_s;
  }
}

TEST(WindField, CrossWindGustFollowsTheSecondOrderDrydenCorrelation) {
  // Dryden's (1 + sqrt(3) T s) / (1 + T s)^2 has autocorrelation (1 - tau / (2 T)) e^(-tau/T).
  WindParams params;
  params.mean_speed_m_s = 3.0;
  params.gust_std_m_s = 1.0;
  params.gust_length_m = 15.0;  // T = 5 s; mean wind along x, so y is across it
  WindField wind(params, MakeNoiseSource(12, "wind"));
  const double dt_s = 0.01;
  std::vector<double> y;
  for (int n = 0; n < 2'000'000; ++n) {
    wind.Step(dt_s);
    y.push_back(wind.gust_W().y());
  }
  for (const double tau_s : {2.5, 5.0, 10.0}) {
    const int lag = static_cast<int>(tau_s / dt_s);
    double c0 = 0.0, c1 = 0.0;
    for (std::size_t n = 0; n + lag < y.size(); ++n) {
      c0 += y[n] * y[n];
      c1 += y[n] * y[n + lag];
    }
    EXPECT_NEAR(c1 / c0, (1.0 - tau_s / 10.0) * std::exp(-tau_s / 5.0), 0.05) << tau_s;
  }
}

TEST(WindField, GustsDecorrelateOverTheCorrelationTime) {
  WindParams params;
  params.mean_speed_m_s = 3.0;
  params.gust_std_m_s = 1.0;
  params.gust_length_m = 15.0;  // T = 5 s
  WindField wind(params, MakeNoiseSource(11, "wind"));
  const double dt_s = 0.01;
  const int lag = static_cast<int>(5.0 / dt_s);
  std::vector<double> x;
  for (int n = 0; n < 2'000'000; ++n) {
    wind.Step(dt_s);
    x.push_back(wind.gust_W().x());
  }
  double c0 = 0.0, c1 = 0.0;
  for (std::size_t n = 0; n + lag < x.size(); ++n) {
    c0 += x[n] * x[n];
    c1 += x[n] * x[n + lag];
  }
  // the autocorrelation at one correlation time is exp(-1)
  EXPECT_NEAR(c1 / c0, std::exp(-1.0), 0.05);
}

}  // namespace
}  // namespace talon::sim
