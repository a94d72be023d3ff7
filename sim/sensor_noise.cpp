#include "sim/sensor_noise.hpp"

#include <algorithm>
#include <cmath>

#include "sim/check.hpp"

#if defined(__SSE2__) && defined(__x86_64__)
#include <emmintrin.h>
#endif

namespace talon::sim {
namespace {

#if defined(__SSE2__) && defined(__x86_64__)
// out[k] = table[index[k]] for the eight 16-bit indices. They are read four at a time through a
// 64-bit register (pextrw, one at a time, would be the loop's bottleneck).
inline void LookUp8(const std::uint8_t* table, __m128i index, std::uint8_t* out) {
  const auto lo = static_cast<std::uint64_t>(_mm_cvtsi128_si64(index));
  const auto hi = static_cast<std::uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(index, index)));
  out[0] = table[lo & 0xffff];
  out[1] = table[(lo >> 16) & 0xffff];
  out[2] = table[(lo >> 32) & 0xffff];
  out[3] = table[lo >> 48];
  out[4] = table[hi & 0xffff];
  out[5] = table[(hi >> 16) & 0xffff];
  out[6] = table[(hi >> 32) & 0xffff];
  out[7] = table[hi >> 48];
}
#endif

}  // namespace

SensorNoise::SensorNoise(double read_noise_std, double electrons_per_level, int width_px,
                         int height_px, std::mt19937_64 random)
    : read_noise_std_(read_noise_std),
      electrons_per_level_(electrons_per_level),
      width_px_(width_px),
      height_px_(height_px),
      random_(std::move(random)) {
  TALON_SIM_CHECK(read_noise_std >= 0.0 && electrons_per_level >= 0.0);
  if (!enabled()) return;
  cv::Mat normals(height_px + kPad_px, (width_px + kPad_px) * 3, CV_32FC1);
  cv::RNG rng(random_());
  rng.fill(normals, cv::RNG::NORMAL, 0.0, kScale);
  normals.convertTo(tile_, CV_8SC1);  // rounds and saturates at +-127 (7.9 sigma)
}

double SensorNoise::Sigma(double level, double gain) const {
  const double read = gain * read_noise_std_;
  const double shot = electrons_per_level_ > 0.0 ? level * gain / electrons_per_level_ : 0.0;
  return std::sqrt(read * read + shot);
}

void SensorNoise::BuildTable(double gain) {
  noisy_.resize(256 * 256);
  for (int level = 0; level < 256; ++level) {
    const double sigma = Sigma(level, gain) / kScale;
    for (int normal = -128; normal < 128; ++normal) {
      const long noisy = std::lround(level + sigma * normal);
      noisy_[level * 256 + (normal & 0xff)] =
          static_cast<std::uint8_t>(std::clamp(noisy, 0L, 255L));
    }
  }
  table_gain_ = gain;
}

void SensorNoise::Apply(double gain, cv::Mat& image) {
  if (!enabled()) return;
  TALON_SIM_CHECK(image.type() == CV_8UC3 && image.cols == width_px_ && image.rows == height_px_ &&
                  gain >= 1.0);
  if (gain != table_gain_) BuildTable(gain);
  std::uniform_int_distribution<int> dx(0, 3 * kPad_px - 1);
  std::uniform_int_distribution<int> dy(0, kPad_px - 1);
  const int x0 = dx(random_);
  const int y0 = dy(random_);
  const std::uint8_t* table = noisy_.data();
  const int count = 3 * width_px_;
  for (int row = 0; row < height_px_; ++row) {
    std::uint8_t* pixel = image.ptr<std::uint8_t>(row);
    const std::uint8_t* normal = tile_.ptr<std::uint8_t>(row + y0) + x0;
    int i = 0;
#if defined(__SSE2__) && defined(__x86_64__)
    // Interleaving 16 normals with 16 levels makes the 16 table indices (level << 8 | normal)
    // in one instruction each half; the loads stay scalar (a 64 KiB table has no vector
    // lookup), but the work around them shrinks threefold.
    for (; i + 16 <= count; i += 16) {
      const __m128i level = _mm_loadu_si128(reinterpret_cast<const __m128i*>(pixel + i));
      const __m128i unit = _mm_loadu_si128(reinterpret_cast<const __m128i*>(normal + i));
      const __m128i lo = _mm_unpacklo_epi8(unit, level);
      const __m128i hi = _mm_unpackhi_epi8(unit, level);
      LookUp8(table, lo, pixel + i);
      LookUp8(table, hi, pixel + i + 8);
    }
#endif
    for (; i < count; ++i)
      pixel[i] = table[(pixel[i] << 8) | normal[i]];
  }
}

}  // namespace talon::sim
