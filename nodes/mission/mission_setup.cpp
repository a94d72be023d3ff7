#include "nodes/mission/mission_setup.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace talon::nodes {

void MissionSetup::Validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("mission setup: " + what);
  };
  require(std::isfinite(arena_height_m) && arena_height_m > 2.0, "arena_height_m must exceed 2 m");
  require(p_W_home.allFinite(), "p_W_home must be finite");
  require(arena.Contains(p_W_home.head<2>()), "the home point must lie inside the arena");
  require(std::isfinite(time_limit_s) && time_limit_s > 0.0, "time_limit_s must be positive");
  require(balloons_expected >= 0, "balloons_expected must not be negative");
  require(std::isfinite(search_margin_m) && search_margin_m >= 0.0,
          "search_margin_m must not be negative");
  require(std::isfinite(fence_margin_m) && fence_margin_m >= 0.0,
          "fence_margin_m must not be negative");
  require(std::isfinite(balloon_min_height_m), "balloon_min_height_m must be finite");
  require(std::isfinite(balloon_outside_m) && balloon_outside_m >= 0.0,
          "balloon_outside_m must not be negative");
  require(std::isfinite(takeoff_height_m) && takeoff_height_m >= 0.0,
          "takeoff_height_m must not be negative");
  require(std::isfinite(takeoff_height_tolerance_m) && takeoff_height_tolerance_m > 0.0,
          "takeoff_height_tolerance_m must be positive");
}

}  // namespace talon::nodes
