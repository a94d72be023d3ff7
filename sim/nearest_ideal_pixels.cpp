#include "sim/nearest_ideal_pixels.hpp"

#include <algorithm>
#include <cmath>

namespace talon::sim {
namespace {

using perception::CameraIntrinsics;
using perception::PinholeCamera;

Eigen::Vector2i Nearest(const CameraIntrinsics& ideal, const Eigen::Vector2d& xy) {
  return {std::clamp(static_cast<int>(std::lround(ideal.fx_px * xy.x() + ideal.cx_px)), 0,
                     ideal.width_px - 1),
          std::clamp(static_cast<int>(std::lround(ideal.fy_px * xy.y() + ideal.cy_px)), 0,
                     ideal.height_px - 1)};
}

// Whether value rounds the same for any error under 1e-6 px.
bool FarFromRoundingBoundary(double value_px) {
  return std::abs(value_px - std::floor(value_px) - 0.5) > 1e-6;
}

// Solves Distort(xy) = xy_d from xy by Newton's method; false when it does not converge. A step
// under 1e-9 leaves an error of the order of its square (the convergence is quadratic), far
// inside the 1e-6 px (3e-9 here) that FarFromRoundingBoundary allows.
bool Undistort(const perception::RadialTangentialDistortion& d, const Eigen::Vector2d& xy_d,
               Eigen::Vector2d& xy) {
  for (int iteration = 0; iteration < 12; ++iteration) {
    const double x = xy.x();
    const double y = xy.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
    const double radial_r2 = d.k1 + r2 * (2.0 * d.k2 + r2 * 3.0 * d.k3);
    const double fx = x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x) - xy_d.x();
    const double fy = y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y - xy_d.y();
    const double j_xx = radial + 2.0 * x * x * radial_r2 + 2.0 * d.p1 * y + 6.0 * d.p2 * x;
    const double j_xy = 2.0 * x * y * radial_r2 + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
    const double j_yy = radial + 2.0 * y * y * radial_r2 + 6.0 * d.p1 * y + 2.0 * d.p2 * x;
    const double det = j_xx * j_yy - j_xy * j_xy;
    if (!(std::abs(det) > 1e-6)) return false;
    const Eigen::Vector2d step((j_yy * fx - j_xy * fy) / det, (j_xx * fy - j_xy * fx) / det);
    xy -= step;
    if (step.norm() < 1e-9) return true;
  }
  return false;
}

}  // namespace

std::vector<Eigen::Vector2i> NearestIdealPixels(const PinholeCamera& lens,
                                                const CameraIntrinsics& ideal) {
  const CameraIntrinsics& k = lens.intrinsics();
  std::vector<Eigen::Vector2i> pixels;
  pixels.reserve(static_cast<std::size_t>(k.width_px) * k.height_px);
  for (int v = 0; v < k.height_px; ++v) {
    // Each solve starts from the line through the row's two solutions before it.
    Eigen::Vector2d before = Eigen::Vector2d::Zero();
    Eigen::Vector2d last = Eigen::Vector2d::Zero();
    for (int u = 0; u < k.width_px; ++u) {
      const Eigen::Vector2d xy_d((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px);
      Eigen::Vector2d xy = u == 0 ? xy_d : u == 1 ? last : 2.0 * last - before;
      const bool converged = Undistort(k.distortion, xy_d, xy);
      if (converged && FarFromRoundingBoundary(ideal.fx_px * xy.x() + ideal.cx_px) &&
          FarFromRoundingBoundary(ideal.fy_px * xy.y() + ideal.cy_px)) {
        pixels.push_back(Nearest(ideal, xy));
      } else {
        xy = lens.PixelToNormalised({u, v});
        pixels.push_back(Nearest(ideal, xy));
      }
      before = last;
      last = xy;
    }
  }
  return pixels;
}

std::vector<Eigen::Vector2i> NearestIdealPixelsByPixelToNormalised(const PinholeCamera& lens,
                                                                   const CameraIntrinsics& ideal) {
  const CameraIntrinsics& k = lens.intrinsics();
  std::vector<Eigen::Vector2i> pixels;
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u)
      pixels.push_back(Nearest(ideal, lens.PixelToNormalised({u, v})));
  }
  return pixels;
}

}  // namespace talon::sim
