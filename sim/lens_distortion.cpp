#include "sim/lens_distortion.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace talon::sim {
namespace {

using perception::CameraIntrinsics;
using perception::PinholeCamera;

// Ideal pixels to spare around what the lens sees, so bilinear reads stay inside.
constexpr double kMargin_px = 2.0;

// The ideal pinhole with the lens's focal lengths whose image covers the undistorted rays of
// every pixel on the lens image's border (distortion is monotonic, so the border bounds it).
CameraIntrinsics IdealCovering(const PinholeCamera& lens) {
  const CameraIntrinsics& k = lens.intrinsics();
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  auto include = [&](double u, double v) {
    const Eigen::Vector2d xy = lens.PixelToNormalised({u, v});
    x_min = std::min(x_min, xy.x());
    x_max = std::max(x_max, xy.x());
    y_min = std::min(y_min, xy.y());
    y_max = std::max(y_max, xy.y());
  };
  const double right = k.width_px - 0.5;
  const double bottom = k.height_px - 0.5;
  for (int u = 0; u <= k.width_px; ++u) {
    include(u - 0.5, -0.5);
    include(u - 0.5, bottom);
  }
  for (int v = 0; v <= k.height_px; ++v) {
    include(-0.5, v - 0.5);
    include(right, v - 0.5);
  }
  CameraIntrinsics ideal = k;
  ideal.distortion = {};
  ideal.width_px = static_cast<int>(std::ceil(k.fx_px * (x_max - x_min) + 2.0 * kMargin_px));
  ideal.height_px = static_cast<int>(std::ceil(k.fy_px * (y_max - y_min) + 2.0 * kMargin_px));
  // The ray x_min falls on the ideal pixel kMargin_px - 0.5 (pixel edges at -0.5).
  ideal.cx_px = kMargin_px - 0.5 - k.fx_px * x_min;
  ideal.cy_px = kMargin_px - 0.5 - k.fy_px * y_min;
  return ideal;
}

}  // namespace

LensDistortion::LensDistortion(const PinholeCamera& lens) : ideal_(IdealCovering(lens)) {
  const CameraIntrinsics& k = lens.intrinsics();
  const CameraIntrinsics& ideal = ideal_.intrinsics();
  cv::Mat map_x(k.height_px, k.width_px, CV_32FC1);
  cv::Mat map_y(k.height_px, k.width_px, CV_32FC1);
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const Eigen::Vector2d xy = lens.PixelToNormalised({u, v});
      map_x.at<float>(v, u) = static_cast<float>(ideal.fx_px * xy.x() + ideal.cx_px);
      map_y.at<float>(v, u) = static_cast<float>(ideal.fy_px * xy.y() + ideal.cy_px);
    }
  }
  // Fixed-point maps: remap's fast path.
  cv::convertMaps(map_x, map_y, map_xy_, map_fraction_, CV_16SC2);
}

void LensDistortion::Apply(const cv::Mat& ideal_image, cv::Mat& image) const {
  cv::remap(ideal_image, image, map_xy_, map_fraction_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
}

}  // namespace talon::sim
