// The downward rangefinder (sim/rangefinder.cpp) against the geometry of a beam to the floor.
#include "sim/rangefinder.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "sim/seeding.hpp"

namespace talon::sim {
namespace {

MultirotorState At(double height_m, double roll_rad = 0.0, double pitch_rad = 0.0) {
  MultirotorState state;
  state.p_WB = Eigen::Vector3d(10.0, 20.0, height_m);
  state.q_WB = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
               Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
               Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX());
  return state;
}

RangefinderParams Noiseless() {
  RangefinderParams params;
  params.noise_std_m = 0.0;
  return params;
}

TEST(Rangefinder, LevelItReadsTheHeight) {
  Rangefinder sensor(Noiseless(), MakeNoiseSource(1, "rangefinder"));
  EXPECT_NEAR(*sensor.Measure(At(4.0)), 4.0, 1e-12);
}

TEST(Rangefinder, TiltedItReadsTheSlantRangeHeightOverCosTilt) {
  // Rolled by a and pitched by b, body z makes cos(tilt) = cos(a) cos(b) with world z.
  Rangefinder sensor(Noiseless(), MakeNoiseSource(1, "rangefinder"));
  const double roll_rad = 0.3, pitch_rad = -0.2;
  EXPECT_NEAR(*sensor.Measure(At(4.0, roll_rad, pitch_rad)),
              4.0 / (std::cos(roll_rad) * std::cos(pitch_rad)), 1e-12);
}

TEST(Rangefinder, NoReadingBeyondItsSpanOrWithTheBeamAboveTheHorizon) {
  Rangefinder sensor(Noiseless(), MakeNoiseSource(1, "rangefinder"));
  EXPECT_FALSE(sensor.Measure(At(41.0)).has_value());
  EXPECT_FALSE(sensor.Measure(At(0.01)).has_value());
  EXPECT_FALSE(sensor.Measure(At(4.0, std::numbers::pi)).has_value()) << "upside down";
  EXPECT_FALSE(sensor.Measure(At(4.0, 0.5 * std::numbers::pi)).has_value()) << "on its side";
}

TEST(Rangefinder, ItsNoiseHasTheStatedStandardDeviationAndNoBias) {
  RangefinderParams params;
  params.noise_std_m = 0.02;
  Rangefinder sensor(params, MakeNoiseSource(2, "rangefinder"));
  const int n = 20000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const double error_m = *sensor.Measure(At(4.0)) - 4.0;
    sum += error_m;
    sum2 += error_m * error_m;
  }
  // The mean of n samples has std 0.02 / sqrt(n) = 1.4e-4 m; the variance's relative std is
  // sqrt(2 / n) = 1 %.
  EXPECT_NEAR(sum / n, 0.0, 6e-4);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.02 * 0.04);
}

}  // namespace
}  // namespace talon::sim
