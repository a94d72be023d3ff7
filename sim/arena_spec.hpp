#pragma once

#include <Eigen/Core>

namespace talon::sim {

/// The netted arena: the box [0, length] x [0, width] x [0, height] in world ENU, its sides
/// closed by nets, and the take-off zone, a rectangle on the ground inside it.
struct ArenaSpec {
  double length_m = 100.0;
  double width_m = 40.0;
  double height_m = 20.0;
  /// Corner of the take-off zone nearest the world origin, and its size.
  Eigen::Vector2d takeoff_min_W = Eigen::Vector2d(2.0, 15.0);
  Eigen::Vector2d takeoff_size_m = Eigen::Vector2d(10.0, 10.0);
  /// The nets are a square mesh of cords: the spacing of the cords' centre lines and the
  /// cords' thickness. Cameras draw and the depth camera ray-casts this mesh.
  double net_mesh_m = 0.25;
  double net_cord_m = 0.012;

  /// Whether a point on the ground (x, y) lies inside the nets, at least margin_m from them.
  bool Contains(const Eigen::Vector2d& p_W, double margin_m = 0.0) const {
    return p_W.x() >= margin_m && p_W.x() <= length_m - margin_m && p_W.y() >= margin_m &&
           p_W.y() <= width_m - margin_m;
  }
};

}  // namespace talon::sim
