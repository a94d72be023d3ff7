#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

namespace talon::sim {

/// Read and shot noise of an image sensor, added to an 8-bit image, each channel apart:
///   variance = (gain * read_noise_std)^2 + level * gain / electrons_per_level   (levels^2)
/// where level is the pixel's noiseless value. Drawing 900k normals a frame would cost more
/// than rendering it, so a tile of quantised unit normals a little larger than the image is
/// drawn once and read at a random offset each frame, and each pixel's noisy value is looked
/// up in a table of (level, normal) built for the frame's gain: one load per channel.
/// Neighbouring frames' noise is independent; a frame repeats one of 49k patterns, which
/// nothing downstream can exploit.
class SensorNoise {
 public:
  /// Noise for images of width_px x height_px, 3 channels; random draws the tile and the
  /// offsets.
  SensorNoise(double read_noise_std, double electrons_per_level, int width_px, int height_px,
              std::mt19937_64 random);

  /// Whether there is any noise to add.
  bool enabled() const { return read_noise_std_ > 0.0 || electrons_per_level_ > 0.0; }
  /// The standard deviation at a noiseless level and analogue gain.
  double Sigma(double level, double gain) const;
  /// Adds one frame's noise at the analogue gain to image (CV_8UC3 of the size given).
  void Apply(double gain, cv::Mat& image);

 private:
  static constexpr int kPad_px = 128;
  /// Unit normals are stored as round(kScale * n) in 8 bits (clipped near 8 sigma).
  static constexpr int kScale = 16;

  void BuildTable(double gain);

  double read_noise_std_ = 0.0;
  double electrons_per_level_ = 0.0;
  int width_px_ = 0;
  int height_px_ = 0;
  std::mt19937_64 random_;
  /// (height + pad) rows of (width + pad) * 3 signed normals.
  cv::Mat tile_;
  /// noisy_[level * 256 + (normal & 0xff)]: the noisy level, for table_gain_.
  std::vector<std::uint8_t> noisy_;
  double table_gain_ = 0.0;
};

}  // namespace talon::sim
