#include "nodes/mission/mission_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace talon::nodes {

void MissionParams::Validate() const {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("MissionParams: ") + what);
  };
  const auto positive = [](double x) { return x > 0.0 && std::isfinite(x); };
  require(positive(tick_period_s), "tick_period_s must be positive");
  require(positive(fence_decel_m_s2), "fence_decel_m_s2 must be positive");
  require(fence_reaction_s >= 0.0 && std::isfinite(fence_reaction_s),
          "fence_reaction_s must be finite and >= 0");
  require(fence_estimate_margin_m >= 0.0 && std::isfinite(fence_estimate_margin_m),
          "fence_estimate_margin_m must be finite and >= 0");
  require(depth_pairing_s >= 0.0 && std::isfinite(depth_pairing_s),
          "depth_pairing_s must be finite and >= 0");
  require(positive(max_view_age_s), "max_view_age_s must be positive");
  require(positive(max_image_gap_s), "max_image_gap_s must be positive");
  require(kept_depth_images >= 1 && kept_depth_images <= 64, "kept_depth_images must be in 1..64");
  require(max_pole_lean_m >= 0.0 && std::isfinite(max_pole_lean_m),
          "max_pole_lean_m must be finite and >= 0");
  require(positive(pole_lean_step_m), "pole_lean_step_m must be positive");
  require(popped_unseen_reach_m >= 0.0 && std::isfinite(popped_unseen_reach_m),
          "popped_unseen_reach_m must be finite and not negative");
  require(bare_pole_height_m >= 0.0 && std::isfinite(bare_pole_height_m),
          "bare_pole_height_m must be finite and not negative");
  require(max_pole_lean_m / pole_lean_step_m <= 100.0,
          "max_pole_lean_m / pole_lean_step_m must be at most 100 (points per sighting)");
  require(same_balloon_across_uavs_m >= 0.0 && std::isfinite(same_balloon_across_uavs_m),
          "same_balloon_across_uavs_m must be finite and >= 0");
  require(same_balloon_as_target_m >= 0.0 && std::isfinite(same_balloon_as_target_m),
          "same_balloon_as_target_m must be finite and >= 0");
  require(position_drift_m_sqrt_s >= 0.0 && std::isfinite(position_drift_m_sqrt_s),
          "position_drift_m_sqrt_s must be finite and >= 0");
}

}  // namespace talon::nodes
