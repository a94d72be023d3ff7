#pragma once

#include <Eigen/Geometry>
#include <algorithm>

#include "perception/camera/camera_intrinsics.hpp"

namespace talon::sim {

/// The geometry the depth renderer casts with. A pixel's ray from the camera's centre is
/// p_C(z) = z * d_C with d_C = (x, y, 1), (x, y) the pixel's normalised coordinates, so the
/// ray parameter of a hit is its depth z directly. Every function returns +infinity when the
/// ray misses or the hit is not in front (z <= 0).

/// The sphere (centre c_C, radius): the smaller root of |z d - c|^2 = r^2.
double RaySphereDepth(const Eigen::Vector3d& d_C, const Eigen::Vector3d& c_C, double radius_m);

/// The capsule of the segment a_C-b_C and radius: its side, else its end caps.
double RayCapsuleDepth(const Eigen::Vector3d& d_C, const Eigen::Vector3d& a_C,
                       const Eigen::Vector3d& b_C, double radius_m);

/// The box of half sizes half_m centred on D's origin along D's axes, X_DC the camera's pose
/// in D (slab test).
double RayBoxDepth(const Eigen::Vector3d& d_C, const Eigen::Isometry3d& X_DC,
                   const Eigen::Vector3d& half_m);

/// Pixels u0..u1 x v0..v1 (inclusive) whose centre rays may meet an object; empty when none.
struct PixelRect {
  int u0 = 0, u1 = -1, v0 = 0, v1 = -1;
  bool empty() const { return u1 < u0 || v1 < v0; }
};

/// The pixels a ball may cover, clamped to the image of the ideal pinhole k. Exact in each
/// image axis: x/z over the ball spans tan(theta -+ alpha), theta the centre's angle from the
/// optical axis in the xz-plane and alpha = asin(r / |(c_x, c_z)|) (the same in yz for y/z);
/// a side past 90 degrees is unbounded, a ball wholly behind the camera covers nothing.
PixelRect SphereImageRect(const Eigen::Vector3d& c_C, double radius_m,
                          const perception::CameraIntrinsics& k);

/// The pixels a capsule may cover: its segment is clipped to z >= radius (the parts nearer
/// the camera's plane are closer than any depth camera's minimum depth), and a capsule's
/// angular extent from the camera is that of its two end balls.
PixelRect CapsuleImageRect(const Eigen::Vector3d& a_C, const Eigen::Vector3d& b_C, double radius_m,
                           const perception::CameraIntrinsics& k);

/// The cords of a net's mesh along one axis: thickness cord_m, centred every mesh_m (at
/// k * mesh_m). Defined here so the renderer's per-pixel loop inlines it.
struct CordMesh {
  double mesh_m = 0.25;
  double cord_m = 0.012;

  /// Fraction of [start_m, start_m + width_m] covered by cords; inv_width_m = 1 / width_m > 0.
  double Coverage(double start_m, double width_m, double inv_width_m) const {
    return std::clamp((CoveredUpTo(start_m + width_m) - CoveredUpTo(start_m)) * inv_width_m, 0.0,
                      1.0);
  }

 private:
  // Covered length of [0, x] (any x), up to a constant: the cords are [k m, k m + t] in x + t/2.
  double CoveredUpTo(double x_m) const {
    const double shifted_m = x_m + 0.5 * cord_m;
    // floor without a libm call (the baseline x86-64 has no rounding instruction).
    double periods = static_cast<double>(static_cast<long long>(shifted_m / mesh_m));
    if (periods * mesh_m > shifted_m) periods -= 1.0;
    return periods * cord_m + std::min(shifted_m - periods * mesh_m, cord_m);
  }
};

/// Fraction of the interval [start_m, start_m + width_m] covered by cords of thickness cord_m
/// centred every mesh_m (at k * mesh_m).
double CordCoverage1D(double start_m, double width_m, double mesh_m, double cord_m);

}  // namespace talon::sim
