#include "sim/sensor_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/seeding.hpp"

namespace talon::sim {
namespace {

constexpr int kWidth_px = 320;
constexpr int kHeight_px = 240;

// Mean and variance over every channel of a frame of flat level, after the noise.
struct Moments {
  double mean = 0.0;
  double variance = 0.0;
};
Moments NoisyFlat(SensorNoise& noise, int level, double gain) {
  cv::Mat image(kHeight_px, kWidth_px, CV_8UC3, cv::Scalar::all(level));
  noise.Apply(gain, image);
  cv::Scalar mean, std;
  cv::meanStdDev(image.reshape(1), mean, std);
  return {mean[0], std[0] * std[0]};
}

TEST(SensorNoise, VarianceIsReadNoiseSquaredPlusLevelOverElectronsPerLevel) {
  // given read noise 1.5 levels and 40 electrons per level
  const double read = 1.5;
  const double electrons = 40.0;
  SensorNoise noise(read, electrons, kWidth_px, kHeight_px, MakeNoiseSource(3, "noise"));
  for (const int level : {20, 100, 200}) {
    for (const double gain : {1.0, 4.0}) {
      // when a flat patch of that level is exposed at that gain
      const Moments m = NoisyFlat(noise, level, gain);
      // then var = (g read)^2 + L g / e, plus 1/12 for rounding the result to whole levels
      const double want = gain * gain * read * read + level * gain / electrons + 1.0 / 12.0;
      EXPECT_NEAR(m.variance, want, 0.04 * want) << "level " << level << " gain " << gain;
      EXPECT_NEAR(m.mean, level, 0.05) << "level " << level << " gain " << gain;
    }
  }
}

TEST(SensorNoise, ShotNoiseAloneGrowsWithTheLevel) {
  SensorNoise noise(0.0, 10.0, kWidth_px, kHeight_px, MakeNoiseSource(4, "noise"));
  EXPECT_NEAR(NoisyFlat(noise, 50, 1.0).variance, 50.0 / 10.0 + 1.0 / 12.0, 0.2);
  EXPECT_NEAR(NoisyFlat(noise, 200, 1.0).variance, 200.0 / 10.0 + 1.0 / 12.0, 0.8);
}

TEST(SensorNoise, SuccessiveFramesDrawDifferentNoiseAndSeedsRepeat) {
  SensorNoise a(2.0, 40.0, kWidth_px, kHeight_px, MakeNoiseSource(5, "noise"));
  SensorNoise b(2.0, 40.0, kWidth_px, kHeight_px, MakeNoiseSource(5, "noise"));
  SensorNoise other(2.0, 40.0, kWidth_px, kHeight_px, MakeNoiseSource(6, "noise"));
  auto frame = [](SensorNoise& noise) {
    cv::Mat image(kHeight_px, kWidth_px, CV_8UC3, cv::Scalar::all(120));
    noise.Apply(1.0, image);
    return image;
  };
  const cv::Mat a1 = frame(a);
  const cv::Mat a2 = frame(a);
  EXPECT_EQ(cv::norm(a1, frame(b), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a1, a2, cv::NORM_L1), 1e5);
  EXPECT_GT(cv::norm(a1, frame(other), cv::NORM_L1), 1e5);
}

TEST(SensorNoise, EveryMachineDrawsTheSameNoise) {
  // given two sources of the same seed, one held to the scalar path (no AVX2)
  SensorNoise vector(1.5, 40.0, kWidth_px + 7, kHeight_px, MakeNoiseSource(6, "noise"));
  SensorNoise scalar(1.5, 40.0, kWidth_px + 7, kHeight_px, MakeNoiseSource(6, "noise"));
  scalar.UseScalarPath();
  // when both noise a ramp over every level (and a width that leaves a ragged row end)
  cv::Mat ramp(kHeight_px, kWidth_px + 7, CV_8UC3);
  for (int row = 0; row < ramp.rows; ++row)
    for (int i = 0; i < 3 * ramp.cols; ++i)
      ramp.ptr<std::uint8_t>(row)[i] = static_cast<std::uint8_t>((row * 31 + i) % 256);
  for (const double gain : {1.0, 3.7, 40.0}) {
    cv::Mat a = ramp.clone();
    cv::Mat b = ramp.clone();
    vector.Apply(gain, a);
    scalar.Apply(gain, b);
    // then the frames agree to the bit
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << "gain " << gain;
    EXPECT_GT(cv::norm(a, ramp, cv::NORM_L1), 1e4) << "gain " << gain;
  }
}

TEST(SensorNoise, Avx512DrawsTheSameNoiseAsAvx2) {
  // given two sources of the same seed, one held to AVX2 at most
  SensorNoise widest(1.5, 40.0, kWidth_px + 29, kHeight_px, MakeNoiseSource(8, "noise"));
  SensorNoise avx2(1.5, 40.0, kWidth_px + 29, kHeight_px, MakeNoiseSource(8, "noise"));
  avx2.UseAvx2Path();
  // when both noise a ramp over every level (a width that leaves a ragged row end for each)
  cv::Mat ramp(kHeight_px, kWidth_px + 29, CV_8UC3);
  for (int row = 0; row < ramp.rows; ++row)
    for (int i = 0; i < 3 * ramp.cols; ++i)
      ramp.ptr<std::uint8_t>(row)[i] = static_cast<std::uint8_t>((row * 37 + i) % 256);
  for (const double gain : {1.0, 2.3, 40.0}) {
    cv::Mat a = ramp.clone();
    cv::Mat b = ramp.clone();
    widest.Apply(gain, a);
    avx2.Apply(gain, b);
    // then the frames agree to the bit
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << "gain " << gain;
  }
}

TEST(SensorNoise, NoneLeavesTheImageAlone) {
  SensorNoise noise(0.0, 0.0, kWidth_px, kHeight_px, MakeNoiseSource(7, "noise"));
  EXPECT_FALSE(noise.enabled());
  cv::Mat image(kHeight_px, kWidth_px, CV_8UC3, cv::Scalar::all(77));
  noise.Apply(1.0, image);
  EXPECT_EQ(cv::norm(image, cv::Mat(image.size(), CV_8UC3, cv::Scalar::all(77)), cv::NORM_INF),
            0.0);
}

}  // namespace
}  // namespace talon::sim
