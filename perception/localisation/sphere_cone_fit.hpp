#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace talon::perception {

/// The cone of rays tangent to a sphere, seen from the camera's centre.
struct SphereCone {
  Eigen::Vector3d axis_C = Eigen::Vector3d::UnitZ();  ///< unit ray to the sphere's centre
  double half_angle_rad = 0;  ///< a, with sin(a) = radius / distance to the centre
  double residual_rad = 0;    ///< rms angular misfit of the rays
  int ray_count = 0;
};

/// Fits the tangent cone to unit rays on a sphere's silhouette. Off the optical axis a
/// sphere images as an ellipse, so circle or box fits in the image are biased; the cone is
/// not. Method: gnomonic projection onto the plane normal to the current axis guess, where
/// the cone's section is a circle of radius tan(a); an algebraic circle fit moves the
/// axis to the circle's centre; three rounds converge. nullopt with fewer than 5 rays or a
/// degenerate fit.
std::optional<SphereCone> FitSphereCone(const std::vector<Eigen::Vector3d>& rays_C);

}  // namespace talon::perception
