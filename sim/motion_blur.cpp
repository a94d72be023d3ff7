#include "sim/motion_blur.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/check.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace talon::sim {
namespace {

// Longer blurs are clipped: a camera smearing 40 px is blind anyway, and the cost grows with it.
constexpr double kMaxBlur_px = 40.0;

}  // namespace

Eigen::Vector2d BlurVector_px(double focal_px, const Eigen::Vector3d& w_C,
                              const Eigen::Vector3d& v_C, double depth_m, double exposure_s) {
  TALON_SIM_CHECK(depth_m > 0.0 && exposure_s >= 0.0);
  return exposure_s * focal_px *
         Eigen::Vector2d(-w_C.y() - v_C.x() / depth_m, w_C.x() - v_C.y() / depth_m);
}

void ApplyMotionBlur(const Eigen::Vector2d& blur_px, cv::Mat& image, cv::Mat& scratch) {
  TALON_SIM_CHECK(image.type() == CV_8UC3 && blur_px.allFinite());
  double length_px = blur_px.norm();
  if (length_px <= 1.0) return;
  const Eigen::Vector2d blur = blur_px * (std::min(length_px, kMaxBlur_px) / length_px);
  length_px = std::min(length_px, kMaxBlur_px);
  const int taps = static_cast<int>(std::ceil(length_px)) + 1;
  std::vector<cv::Point> shifts;
  int reach = 0;
  for (int k = 0; k < taps; ++k) {
    const Eigen::Vector2d s = blur * (static_cast<double>(k) / (taps - 1) - 0.5);
    shifts.emplace_back(static_cast<int>(std::lround(s.x())), static_cast<int>(std::lround(s.y())));
    reach = std::max({reach, std::abs(shifts.back().x), std::abs(shifts.back().y)});
  }
  cv::copyMakeBorder(image, scratch, reach, reach, reach, reach, cv::BORDER_REPLICATE);
  const int count = 3 * image.cols;
  // sum / taps as a multiply and a shift (exact to a level). Both fit in 16 bits (taps >= 3,
  // sum <= 41 * 255), so the multiply is SSE2's high half of 16 x 16 bits.
  const auto reciprocal = static_cast<std::uint16_t>((65536U + taps - 1) / taps);
  const auto rounding = static_cast<std::uint16_t>(taps / 2);  // rounds the mean
  std::vector<const std::uint8_t*> rows(taps);
  for (int row = 0; row < image.rows; ++row) {
    for (int k = 0; k < taps; ++k) {
      rows[k] = scratch.ptr<std::uint8_t>(row + reach + shifts[k].y) + 3 * (reach + shifts[k].x);
    }
    std::uint8_t* out = image.ptr<std::uint8_t>(row);
    int i = 0;
#if defined(__SSE2__)
    // Sixteen bytes at a time, their sums kept in registers over the taps.
    const __m128i factor = _mm_set1_epi16(static_cast<std::int16_t>(reciprocal));
    const __m128i zero = _mm_setzero_si128();
    for (; i + 16 <= count; i += 16) {
      __m128i lo = _mm_set1_epi16(static_cast<std::int16_t>(rounding));
      __m128i hi = lo;
      for (int k = 0; k < taps; ++k) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rows[k] + i));
        lo = _mm_add_epi16(lo, _mm_unpacklo_epi8(v, zero));
        hi = _mm_add_epi16(hi, _mm_unpackhi_epi8(v, zero));
      }
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i),
                       _mm_packus_epi16(_mm_mulhi_epu16(lo, factor), _mm_mulhi_epu16(hi, factor)));
    }
#endif
    for (; i < count; ++i) {
      std::uint32_t sum = rounding;
      for (int k = 0; k < taps; ++k)
        sum += rows[k][i];
      out[i] = static_cast<std::uint8_t>((sum * reciprocal) >> 16);
    }
  }
}

}  // namespace talon::sim
