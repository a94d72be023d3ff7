#include "perception/localisation/sphere_cone_fit.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace talon::perception {

std::optional<SphereCone> FitSphereCone(const std::vector<Eigen::Vector3d>& rays_C) {
  const int n = static_cast<int>(rays_C.size());
  if (n < 5) return std::nullopt;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  for (const auto& ray : rays_C)
    axis += ray;
  if (!(axis.norm() > 0)) return std::nullopt;
  axis.normalize();

  double radius = 0;
  double residual = 0;
  for (int round = 0; round < 5; ++round) {
    // Basis (e1, e2, axis); rays project to (u.e1, u.e2) / (u.axis).
    const Eigen::Vector3d helper =
        std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d e1 = axis.cross(helper).normalized();
    const Eigen::Vector3d e2 = axis.cross(e1);
    // Kasa fit: x^2 + y^2 + D x + E y + F = 0, least squares in (D, E, F).
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (const auto& ray : rays_C) {
      const double depth = ray.dot(axis);
      if (!(depth > 0)) return std::nullopt;
      const double x = ray.dot(e1) / depth;
      const double y = ray.dot(e2) / depth;
      const Eigen::Vector3d row(x, y, 1.0);
      normal += row * row.transpose();
      rhs -= row * (x * x + y * y);
    }
    const Eigen::Vector3d def = normal.ldlt().solve(rhs);
    if (!def.allFinite()) return std::nullopt;
    const double xc = -0.5 * def.x();
    const double yc = -0.5 * def.y();
    const double r2 = xc * xc + yc * yc - def.z();
    if (!(r2 > 0)) return std::nullopt;
    radius = std::sqrt(r2);
    axis = (axis + xc * e1 + yc * e2).normalized();
    if (std::hypot(xc, yc) < 1e-13) break;
  }
  // Angular misfit: each ray's angle from the axis against the fitted half angle (atan2
  // keeps precision for the small angles of far balloons, where acos does not).
  const double half_angle = std::atan(radius);
  double sum_sq = 0;
  for (const auto& ray : rays_C) {
    const double angle = std::atan2(ray.cross(axis).norm(), ray.dot(axis));
    sum_sq += (angle - half_angle) * (angle - half_angle);
  }
  residual = std::sqrt(sum_sq / n);
  SphereCone cone;
  cone.axis_C = axis;
  cone.half_angle_rad = half_angle;
  cone.residual_rad = residual;
  cone.ray_count = n;
  return cone;
}

}  // namespace talon::perception
