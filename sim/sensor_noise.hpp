#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

namespace talon::sim {

/// Read and shot noise of an image sensor, added to an 8-bit image, each channel apart:
///   variance = (gain * read_noise_std)^2 + level * gain / electrons_per_level   (levels^2)
/// where level is the pixel's noiseless value, taken at the middle of its 8-level bin (the
/// shot noise's variance is off by at most 4 levels' worth: under 2 % from level 100 up).
/// Drawing 900k normals a frame would cost more than rendering it, so a tile of quantised unit
/// normals a little larger than the image is drawn once and read at a random offset each frame.
/// A pixel's noise is n * sigma in 16-bit fixed point (NoisyLevel), exactly the same on every
/// machine: with AVX2, 32 channels at a time, the bin's sigma looked up by byte shuffles (64 and
/// byte permutes with AVX-512 VBMI);
/// without it, from a table of (level, normal) built for the frame's gain.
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

  /// From now on, the scalar path, as on a machine without AVX2 (a test compares the two).
  void UseScalarPath() {
    use_avx2_ = false;
    use_avx512_ = false;
    table_gain_ = 0.0;
  }
  /// From now on, AVX2 at most, as on a machine without AVX-512.
  void UseAvx2Path() { use_avx512_ = false; }

  /// The noisy value of level for the quantised unit normal (kScale * n) given the bin's
  /// sigma in 1/256 levels: level + round(n * sigma), saturated to 0..255, in the arithmetic
  /// of SSSE3's pmulhrsw, so the vector and scalar paths agree to the bit.
  static std::uint8_t NoisyLevel(int level, int normal, int sigma_q8) {
    const int noise = (normal * 8 * sigma_q8 + 0x4000) >> 15;
    return static_cast<std::uint8_t>(std::clamp(level + noise, 0, 255));
  }

 private:
  static constexpr int kPad_px = 128;
  /// Unit normals are stored as round(kScale * n) in 8 bits (clipped near 8 sigma).
  static constexpr int kScale = 16;
  /// Levels per sigma bin: 32 bins, so two 16-entry byte shuffles find a bin's sigma.
  static constexpr int kBinShift = 3;

  void BuildTables(double gain);

  double read_noise_std_ = 0.0;
  double electrons_per_level_ = 0.0;
  int width_px_ = 0;
  int height_px_ = 0;
  std::mt19937_64 random_;
  /// (height + pad) rows of (width + pad) * 3 signed normals.
  cv::Mat tile_;
  /// sigma_q8_[bin]: the bin's sigma in 1/256 levels, for table_gain_.
  std::array<std::int16_t, 32> sigma_q8_{};
  /// noisy_[level * 256 + (normal & 0xff)]: the noisy level, for table_gain_ (scalar path).
  std::vector<std::uint8_t> noisy_;
  bool use_avx2_ = false;
  bool use_avx512_ = false;
  double table_gain_ = 0.0;
};

}  // namespace talon::sim
