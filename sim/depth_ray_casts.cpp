#include "sim/depth_ray_casts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace talon::sim {
namespace {

constexpr double kMiss = std::numeric_limits<double>::infinity();

// The smaller positive root of a z^2 + 2 b z + c = 0, or kMiss.
double NearRoot(double a, double b, double c) {
  const double h = b * b - a * c;
  if (h < 0.0) return kMiss;
  const double z = (-b - std::sqrt(h)) / a;
  return z > 0.0 ? z : kMiss;
}

// Range of s/z over a disc in the (s, z) plane centred (cs, cz): [lo, hi], infinite where a
// tangent is at or past 90 degrees from the axis; false when the disc is wholly behind.
bool TangentRange(double cs, double cz, double radius_m, double& lo, double& hi) {
  const double distance_m = std::hypot(cs, cz);
  if (distance_m <= radius_m) {
    lo = -kMiss;
    hi = kMiss;
    return true;
  }
  const double theta = std::atan2(cs, cz);
  const double alpha = std::asin(radius_m / distance_m);
  constexpr double kQuarter = 0.5 * std::numbers::pi;
  if (theta + alpha <= -kQuarter || theta - alpha >= kQuarter) return false;
  lo = theta - alpha <= -kQuarter ? -kMiss : std::tan(theta - alpha);
  hi = theta + alpha >= kQuarter ? kMiss : std::tan(theta + alpha);
  return true;
}

// Pixels whose centre's normalised coordinate (p - c) / f lies in [lo, hi], within [0, n).
void PixelSpan(double lo, double hi, double f_px, double c_px, int n, int& first, int& last) {
  const double a = std::max(-1.0, c_px + f_px * std::max(lo, -1e6));
  const double b = std::min(static_cast<double>(n), c_px + f_px * std::min(hi, 1e6));
  first = static_cast<int>(std::floor(a));
  last = static_cast<int>(std::ceil(b));
  first = std::max(first, 0);
  last = std::min(last, n - 1);
}

}  // namespace

double RaySphereDepth(const Eigen::Vector3d& d_C, const Eigen::Vector3d& c_C, double radius_m) {
  return NearRoot(d_C.squaredNorm(), -d_C.dot(c_C), c_C.squaredNorm() - radius_m * radius_m);
}

double RayCapsuleDepth(const Eigen::Vector3d& d_C, const Eigen::Vector3d& a_C,
                       const Eigen::Vector3d& b_C, double radius_m) {
  // With q = z d - a and e = b - a, the side is |q|^2 |e|^2 - (q.e)^2 = r^2 |e|^2.
  const Eigen::Vector3d e = b_C - a_C;
  const Eigen::Vector3d o = -a_C;
  const double ee = e.squaredNorm();
  const double ed = e.dot(d_C);
  const double eo = e.dot(o);
  const double a = ee * d_C.squaredNorm() - ed * ed;
  if (a > 1e-12 * ee) {
    const double b = ee * d_C.dot(o) - eo * ed;
    const double c = ee * o.squaredNorm() - eo * eo - radius_m * radius_m * ee;
    const double z = NearRoot(a, b, c);
    const double along = eo + z * ed;
    if (z < kMiss && along > 0.0 && along < ee) return z;
  }
  return std::min(RaySphereDepth(d_C, a_C, radius_m), RaySphereDepth(d_C, b_C, radius_m));
}

double RayBoxDepth(const Eigen::Vector3d& d_C, const Eigen::Isometry3d& X_DC,
                   const Eigen::Vector3d& half_m) {
  const Eigen::Vector3d o_D = X_DC.translation();
  const Eigen::Vector3d d_D = X_DC.linear() * d_C;
  double near = 0.0;
  double far = kMiss;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d_D[i]) < 1e-12) {
      if (std::abs(o_D[i]) > half_m[i]) return kMiss;
      continue;
    }
    double z0 = (-half_m[i] - o_D[i]) / d_D[i];
    double z1 = (half_m[i] - o_D[i]) / d_D[i];
    if (z0 > z1) std::swap(z0, z1);
    near = std::max(near, z0);
    far = std::min(far, z1);
    if (far < near) return kMiss;
  }
  return near > 0.0 ? near : kMiss;
}

PixelRect SphereImageRect(const Eigen::Vector3d& c_C, double radius_m,
                          const perception::CameraIntrinsics& k) {
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  PixelRect rect;
  if (!TangentRange(c_C.x(), c_C.z(), radius_m, x_lo, x_hi) ||
      !TangentRange(c_C.y(), c_C.z(), radius_m, y_lo, y_hi)) {
    return rect;
  }
  PixelSpan(x_lo, x_hi, k.fx_px, k.cx_px, k.width_px, rect.u0, rect.u1);
  PixelSpan(y_lo, y_hi, k.fy_px, k.cy_px, k.height_px, rect.v0, rect.v1);
  return rect;
}

PixelRect CapsuleImageRect(const Eigen::Vector3d& a_C, const Eigen::Vector3d& b_C, double radius_m,
                           const perception::CameraIntrinsics& k) {
  Eigen::Vector3d a = a_C;
  Eigen::Vector3d b = b_C;
  const double z_clip = radius_m;
  if (a.z() < z_clip && b.z() < z_clip) return {};
  if (a.z() < z_clip) a = b + (a - b) * ((b.z() - z_clip) / (b.z() - a.z()));
  if (b.z() < z_clip) b = a + (b - a) * ((a.z() - z_clip) / (a.z() - b.z()));
  const PixelRect ra = SphereImageRect(a, radius_m, k);
  const PixelRect rb = SphereImageRect(b, radius_m, k);
  if (ra.empty()) return rb;
  if (rb.empty()) return ra;
  return {std::min(ra.u0, rb.u0), std::max(ra.u1, rb.u1), std::min(ra.v0, rb.v0),
          std::max(ra.v1, rb.v1)};
}

double CordCoverage1D(double start_m, double width_m, double mesh_m, double cord_m) {
  if (width_m <= 0.0) return 0.0;
  return CordMesh{mesh_m, cord_m}.Coverage(start_m, width_m, 1.0 / width_m);
}

}  // namespace talon::sim
