#include "sim/motion_blur.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/check.hpp"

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
  std::vector<std::uint16_t> sum(count);
  // sum / taps as a multiply and a shift, which vectorises (exact to a level).
  const std::uint32_t reciprocal = (65536U + taps - 1) / taps;
  std::vector<const std::uint8_t*> rows(taps);
  for (int row = 0; row < image.rows; ++row) {
    for (int k = 0; k < taps; ++k) {
      rows[k] = scratch.ptr<std::uint8_t>(row + reach + shifts[k].y) + 3 * (reach + shifts[k].x);
    }
    std::fill(sum.begin(), sum.end(), static_cast<std::uint16_t>(taps / 2));  // rounds the mean
    for (int k = 0; k < taps; ++k) {
      const std::uint8_t* source = rows[k];
      for (int i = 0; i < count; ++i)
        sum[i] = static_cast<std::uint16_t>(sum[i] + source[i]);
    }
    std::uint8_t* out = image.ptr<std::uint8_t>(row);
    for (int i = 0; i < count; ++i)
      out[i] = static_cast<std::uint8_t>((sum[i] * reciprocal) >> 16);
  }
}

}  // namespace talon::sim
