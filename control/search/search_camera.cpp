#include "control/search/search_camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "control/common/require.hpp"

namespace talon::control {

void SearchCamera::Validate() const {
  TALON_CONTROL_REQUIRE(width_px > 0 && height_px > 0,
                        "camera resolution must be positive, got " << width_px << "x" << height_px);
  TALON_CONTROL_REQUIRE(std::isfinite(hfov_rad) && hfov_rad > 0.0 && hfov_rad < std::numbers::pi,
                        "camera hfov_rad must be in (0, pi), got " << hfov_rad);
  TALON_CONTROL_REQUIRE(std::isfinite(detection_range_m) && detection_range_m > 0.0,
                        "detection_range_m must be positive, got " << detection_range_m);
  TALON_CONTROL_REQUIRE(std::isfinite(target_diameter_m) && target_diameter_m > 0.0,
                        "target_diameter_m must be positive, got " << target_diameter_m);
  TALON_CONTROL_REQUIRE(std::isfinite(min_target_px) && min_target_px >= 0.0,
                        "min_target_px must be >= 0, got " << min_target_px);
  TALON_CONTROL_REQUIRE(
      std::isfinite(overlap_fraction) && overlap_fraction >= 0.0 && overlap_fraction < 1.0,
      "overlap_fraction must be in [0, 1), got " << overlap_fraction);
}

double SearchCamera::FocalLength_px() const {
  return 0.5 * static_cast<double>(width_px) / std::tan(0.5 * hfov_rad);
}

double SearchCamera::EffectiveRange_m() const {
  if (min_target_px <= 0.0) return detection_range_m;
  return std::min(detection_range_m, target_diameter_m * FocalLength_px() / min_target_px);
}

double SearchCamera::SwathWidth_m() const {
  return 2.0 * EffectiveRange_m() * std::sin(std::min(0.5 * hfov_rad, 0.5 * std::numbers::pi));
}

double SearchCamera::LaneSpacing_m() const {
  return SwathWidth_m() * (1.0 - overlap_fraction);
}

}  // namespace talon::control
