#include "nodes/mission/bare_pole_places.hpp"

#include <cmath>

namespace talon::nodes {

std::vector<control::PoleObstacle> BarePolePlaces(const Eigen::Vector2d& p_W_seen, double top_z_m,
                                                  const std::optional<Eigen::Vector2d>& downwind_W,
                                                  double step_m, double max_lean_m) {
  std::vector<control::PoleObstacle> places = {{p_W_seen, top_z_m}};
  if (!downwind_W || !(step_m > 0.0)) return places;
  for (double upwind_m = step_m; upwind_m <= max_lean_m + 1e-9; upwind_m += step_m) {
    places.push_back({p_W_seen - *downwind_W * upwind_m, std::hypot(top_z_m, upwind_m)});
  }
  return places;
}

}  // namespace talon::nodes
