#include "sim/sensor_noise.hpp"

#include <algorithm>
#include <cmath>

#include "perception/cpu/cpu_features.hpp"
#include "sim/check.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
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

#if defined(__x86_64__)
// image += noise, as the scalar NoisyLevel, 32 channels per step. pshufb looks up 16 bytes, so
// a bin's 16-bit sigma comes from four tables: low and high byte, bins 0-15 and 16-31.
__attribute__((target("avx2"))) void AddNoiseAvx2(const std::array<std::int16_t, 32>& sigma_q8,
                                                  const cv::Mat& tile, int x0, int y0,
                                                  cv::Mat& image) {
  std::uint8_t bytes[4][16];
  for (int bin = 0; bin < 32; ++bin) {
    const auto sigma = static_cast<std::uint16_t>(sigma_q8[bin]);
    bytes[bin / 16][bin % 16] = static_cast<std::uint8_t>(sigma & 0xff);
    bytes[2 + bin / 16][bin % 16] = static_cast<std::uint8_t>(sigma >> 8);
  }
  __m256i tables[4];
  for (int k = 0; k < 4; ++k)
    tables[k] =
        _mm256_broadcastsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(bytes[k])));
  const __m256i low_a = tables[0], low_b = tables[1], high_a = tables[2], high_b = tables[3];
  const __m256i bin_mask = _mm256_set1_epi8(0x1f);
  const __m256i fifteen = _mm256_set1_epi8(15);
  const __m256i zero = _mm256_setzero_si256();
  const int count = 3 * image.cols;
  for (int row = 0; row < image.rows; ++row) {
    std::uint8_t* pixel = image.ptr<std::uint8_t>(row);
    const std::int8_t* normal = tile.ptr<std::int8_t>(row + y0) + x0;
    int i = 0;
    for (; i + 32 <= count; i += 32) {
      const __m256i level = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(pixel + i));
      const __m256i unit = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(normal + i));
      // level >> 3 per byte: a 16-bit shift, masked of the bits the neighbour byte shifted in.
      const __m256i bin = _mm256_and_si256(_mm256_srli_epi16(level, 3), bin_mask);
      const __m256i upper = _mm256_cmpgt_epi8(bin, fifteen);
      const __m256i sigma_low = _mm256_blendv_epi8(_mm256_shuffle_epi8(low_a, bin),
                                                   _mm256_shuffle_epi8(low_b, bin), upper);
      const __m256i sigma_high = _mm256_blendv_epi8(_mm256_shuffle_epi8(high_a, bin),
                                                    _mm256_shuffle_epi8(high_b, bin), upper);
      // Widened within each 128-bit lane, as packus narrows back, so the order survives.
      const __m256i unit_lo = _mm256_srai_epi16(_mm256_unpacklo_epi8(zero, unit), 5);
      const __m256i unit_hi = _mm256_srai_epi16(_mm256_unpackhi_epi8(zero, unit), 5);
      const __m256i noisy_lo = _mm256_add_epi16(
          _mm256_unpacklo_epi8(level, zero),
          _mm256_mulhrs_epi16(unit_lo, _mm256_unpacklo_epi8(sigma_low, sigma_high)));
      const __m256i noisy_hi = _mm256_add_epi16(
          _mm256_unpackhi_epi8(level, zero),
          _mm256_mulhrs_epi16(unit_hi, _mm256_unpackhi_epi8(sigma_low, sigma_high)));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(pixel + i),
                          _mm256_packus_epi16(noisy_lo, noisy_hi));
    }
    for (; i < count; ++i)
      pixel[i] = SensorNoise::NoisyLevel(pixel[i], normal[i], sigma_q8[pixel[i] >> 3]);
  }
}

// The same as AddNoiseAvx2, 64 channels per step: AVX-512 VBMI's byte permute looks a bin's
// sigma bytes up in one 64-entry table each (the 32 bins and their copy), so no blends. The
// masked forms, all lanes on, because the plain ones make g++ 12 warn (-Wmaybe-uninitialized).
__attribute__((target("avx512f,avx512bw,avx512vbmi"))) void AddNoiseAvx512(
    const std::array<std::int16_t, 32>& sigma_q8, const cv::Mat& tile, int x0, int y0,
    cv::Mat& image) {
  alignas(64) std::uint8_t bytes[2][64];
  for (int bin = 0; bin < 64; ++bin) {
    const auto sigma = static_cast<std::uint16_t>(sigma_q8[bin % 32]);
    bytes[0][bin] = static_cast<std::uint8_t>(sigma & 0xff);
    bytes[1][bin] = static_cast<std::uint8_t>(sigma >> 8);
  }
  const __m512i low = _mm512_load_si512(bytes[0]);
  const __m512i high = _mm512_load_si512(bytes[1]);
  const __m512i bin_mask = _mm512_set1_epi8(0x1f);
  const __m512i zero = _mm512_setzero_si512();
  const int count = 3 * image.cols;
  for (int row = 0; row < image.rows; ++row) {
    std::uint8_t* pixel = image.ptr<std::uint8_t>(row);
    const std::int8_t* normal = tile.ptr<std::int8_t>(row + y0) + x0;
    int i = 0;
    for (; i + 64 <= count; i += 64) {
      const __m512i level = _mm512_loadu_si512(pixel + i);
      const __m512i unit = _mm512_loadu_si512(normal + i);
      const __m512i bin = _mm512_and_si512(_mm512_srli_epi16(level, 3), bin_mask);
      const __m512i sigma_low = _mm512_maskz_permutexvar_epi8(~__mmask64{0}, bin, low);
      const __m512i sigma_high = _mm512_maskz_permutexvar_epi8(~__mmask64{0}, bin, high);
      const __m512i unit_lo = _mm512_srai_epi16(_mm512_unpacklo_epi8(zero, unit), 5);
      const __m512i unit_hi = _mm512_srai_epi16(_mm512_unpackhi_epi8(zero, unit), 5);
      const __m512i noisy_lo = _mm512_add_epi16(
          _mm512_unpacklo_epi8(level, zero),
          _mm512_mulhrs_epi16(unit_lo, _mm512_unpacklo_epi8(sigma_low, sigma_high)));
      const __m512i noisy_hi = _mm512_add_epi16(
          _mm512_unpackhi_epi8(level, zero),
          _mm512_mulhrs_epi16(unit_hi, _mm512_unpackhi_epi8(sigma_low, sigma_high)));
      _mm512_storeu_si512(pixel + i, _mm512_packus_epi16(noisy_lo, noisy_hi));
    }
    for (; i < count; ++i)
      pixel[i] = SensorNoise::NoisyLevel(pixel[i], normal[i], sigma_q8[pixel[i] >> 3]);
  }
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
#if defined(__x86_64__)
  use_avx2_ = perception::HasAvx2();
  use_avx512_ = perception::HasAvx512Vbmi();
#endif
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

void SensorNoise::BuildTables(double gain) {
  for (int bin = 0; bin < 32; ++bin) {
    const double middle = (bin << kBinShift) + 0.5 * ((1 << kBinShift) - 1);
    sigma_q8_[bin] =
        static_cast<std::int16_t>(std::min(32767L, std::lround(256.0 * Sigma(middle, gain))));
  }
  if (!use_avx2_) {
    noisy_.resize(256 * 256);
    for (int level = 0; level < 256; ++level) {
      for (int normal = -128; normal < 128; ++normal)
        noisy_[level * 256 + (normal & 0xff)] =
            NoisyLevel(level, normal, sigma_q8_[level >> kBinShift]);
    }
  }
  table_gain_ = gain;
}

void SensorNoise::Apply(double gain, cv::Mat& image) {
  if (!enabled()) return;
  TALON_SIM_CHECK(image.type() == CV_8UC3 && image.cols == width_px_ && image.rows == height_px_ &&
                  gain >= 1.0);
  if (gain != table_gain_) BuildTables(gain);
  std::uniform_int_distribution<int> dx(0, 3 * kPad_px - 1);
  std::uniform_int_distribution<int> dy(0, kPad_px - 1);
  const int x0 = dx(random_);
  const int y0 = dy(random_);
#if defined(__x86_64__)
  if (use_avx512_) {
    AddNoiseAvx512(sigma_q8_, tile_, x0, y0, image);
    return;
  }
  if (use_avx2_) {
    AddNoiseAvx2(sigma_q8_, tile_, x0, y0, image);
    return;
  }
#endif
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
