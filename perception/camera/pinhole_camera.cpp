#include "perception/camera/pinhole_camera.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace talon::perception {

PinholeCamera::PinholeCamera(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics) {
  ValidateIntrinsics(intrinsics_);
  has_distortion_ = !intrinsics_.distortion.IsZero();
}

Eigen::Vector2d PinholeCamera::DistortNormalised(const Eigen::Vector2d& xy) const {
  if (!has_distortion_) return xy;
  const auto& d = intrinsics_.distortion;
  const double x = xy.x();
  const double y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  return {x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x),
          y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y};
}

std::optional<Eigen::Vector2d> PinholeCamera::ProjectToPixel(const Eigen::Vector3d& p_CP) const {
  if (!(p_CP.z() > 0.0)) return std::nullopt;
  const Eigen::Vector2d xy_d = DistortNormalised(p_CP.head<2>() / p_CP.z());
  return Eigen::Vector2d(intrinsics_.fx_px * xy_d.x() + intrinsics_.cx_px,
                         intrinsics_.fy_px * xy_d.y() + intrinsics_.cy_px);
}

std::optional<Eigen::Vector2d> PinholeCamera::ProjectWorldPointToPixel(
    const Eigen::Isometry3d& X_WC, const Eigen::Vector3d& p_WP) const {
  const Eigen::Vector3d p_CP = X_WC.inverse() * p_WP;
  return ProjectToPixel(p_CP);
}

Eigen::Vector2d PinholeCamera::PixelToNormalised(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d xy_d((pixel.x() - intrinsics_.cx_px) / intrinsics_.fx_px,
                             (pixel.y() - intrinsics_.cy_px) / intrinsics_.fy_px);
  if (!has_distortion_) return xy_d;
  // Newton on f(xy) = Distort(xy) - xy_d, starting from the distorted point itself; the
  // Jacobian is by central differences, which is ample for the smooth polynomial model.
  Eigen::Vector2d xy = xy_d;
  constexpr double kStep = 1e-7;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Eigen::Vector2d residual = DistortNormalised(xy) - xy_d;
    if (residual.norm() < 1e-14) break;
    Eigen::Matrix2d jacobian;
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::Vector2d delta = Eigen::Vector2d::Zero();
      delta[axis] = kStep;
      jacobian.col(axis) =
          (DistortNormalised(xy + delta) - DistortNormalised(xy - delta)) / (2.0 * kStep);
    }
    const double det = jacobian.determinant();
    if (!(std::abs(det) > 1e-12)) break;  // Distortion folds over here: keep the last guess.
    xy -= jacobian.inverse() * residual;
  }
  return xy;
}

Eigen::Vector3d PinholeCamera::PixelToRay_C(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d xy = PixelToNormalised(pixel);
  return Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
}

Eigen::Vector2d PinholeCamera::UndistortPixel(const Eigen::Vector2d& pixel) const {
  if (!has_distortion_) return pixel;
  const Eigen::Vector2d xy = PixelToNormalised(pixel);
  return {intrinsics_.fx_px * xy.x() + intrinsics_.cx_px,
          intrinsics_.fy_px * xy.y() + intrinsics_.cy_px};
}

bool PinholeCamera::IsInImage(const Eigen::Vector2d& pixel) const {
  return pixel.x() >= -0.5 && pixel.x() < intrinsics_.width_px - 0.5 && pixel.y() >= -0.5 &&
         pixel.y() < intrinsics_.height_px - 0.5;
}

}  // namespace talon::perception
