#include "sim/lens_distortion.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "sim/check.hpp"
#include "sim/nearest_ideal_pixels.hpp"

namespace talon::sim {
namespace {

using perception::CameraIntrinsics;
using perception::PinholeCamera;

// Ideal pixels to spare around what the lens sees, so every lookup stays inside.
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
  TALON_SIM_CHECK(static_cast<std::int64_t>(ideal.width_px) * ideal.height_px * 3 <
                  std::numeric_limits<std::int32_t>::max());
  // The nearest ideal pixel: the scene is drawn without anti-aliasing, so bilinear weights
  // would only soften its edges, at several times the cost.
  const std::vector<Eigen::Vector2i> nearest = NearestIdealPixels(lens, ideal);
  std::vector<std::int32_t> bytes;
  bytes.reserve(3 * nearest.size());
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const Eigen::Vector2i& xy = nearest[static_cast<std::size_t>(v) * k.width_px + u];
      const std::int32_t source = 3 * (xy.y() * ideal.width_px + xy.x());
      for (int c = 0; c < 3; ++c)
        bytes.push_back(source + c);
      if (u > 0 && source == runs_.back().source + 3 * runs_.back().pixels) {
        ++runs_.back().pixels;
      } else {
        runs_.push_back({source, 1});
      }
    }
  }
  width_px_ = k.width_px;
  height_px_ = k.height_px;
  const std::int32_t ideal_bytes = 3 * ideal.width_px * ideal.height_px;
  if (ByteGather::Supported() && ideal_bytes >= 64) gather_.emplace(bytes, ideal_bytes);
}

void LensDistortion::Apply(const cv::Mat& ideal_image, cv::Mat& image) const {
  const CameraIntrinsics& ideal = ideal_.intrinsics();
  TALON_SIM_CHECK(ideal_image.type() == CV_8UC3 && ideal_image.cols == ideal.width_px &&
                  ideal_image.rows == ideal.height_px && ideal_image.isContinuous());
  image.create(height_px_, width_px_, CV_8UC3);
  TALON_SIM_CHECK(image.isContinuous());
  if (gather_) {
    gather_->Apply(ideal_image.ptr<std::uint8_t>(0), image.ptr<std::uint8_t>(0));
    return;
  }
  // OpenCV's remap gathers one pixel at a time with bounds checks; the map is known in range
  // and mostly runs of consecutive pixels, so runs are copied. Runs are a few pixels long (more
  // near the centre, where the lens barely distorts), too short for memcpy's set-up to pay: each is
  // copied in blocks of kBlock bytes, the last one spilling over the run's end onto pixels the next
  // runs overwrite. Near either image's end, where a block would leave the buffer, the copy is
  // exact.
  constexpr int kBlock = 32;
  const std::uint8_t* source = ideal_image.ptr<std::uint8_t>(0);
  const std::ptrdiff_t source_bytes = ideal_image.datalimit - source;
  std::uint8_t* pixel = image.ptr<std::uint8_t>(0);
  std::ptrdiff_t written = 0;
  const std::ptrdiff_t image_bytes = image.datalimit - pixel;
  for (const Run& run : runs_) {
    const std::uint8_t* from = source + run.source;
    const int bytes = 3 * run.pixels;
    if (run.source + bytes + kBlock > source_bytes || written + bytes + kBlock > image_bytes) {
      std::memcpy(pixel, from, static_cast<std::size_t>(bytes));
    } else {
      for (int done = 0; done < bytes; done += kBlock)
        std::memcpy(pixel + done, from + done, kBlock);
    }
    written += bytes;
    pixel += bytes;
  }
}

}  // namespace talon::sim
