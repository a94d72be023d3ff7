#include "tools/dataset/dataset_params.hpp"

#include <stdexcept>
#include <string>

namespace talon::tools {

void DatasetParams::Validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  if (count <= 0) fail("--count must be at least 1, got " + std::to_string(count));
  // The detector's input is 160x128; much smaller images hold no balloon worth labelling,
  // much larger ones are no camera Talon flies.
  if (width_px < 32 || height_px < 32 || width_px > 4096 || height_px > 4096) {
    fail("--size must be between 32x32 and 4096x4096, got " + std::to_string(width_px) + "x" +
         std::to_string(height_px));
  }
  if (!(hfov_deg > 10 && hfov_deg < 150)) fail("hfov_deg must be in (10, 150) degrees");
  if (negative_tenths < 0 || negative_tenths > 10) fail("negative_tenths must be 0 to 10");
  if (max_balloons < 1) fail("max_balloons must be at least 1");
  if (!(min_range_m > 0.5 && max_range_m > min_range_m))
    fail("need 0.5 < min_range_m < max_range_m");
  if (!(min_diameter_m > 0 && max_diameter_m >= min_diameter_m)) {
    fail("need 0 < min_diameter_m <= max_diameter_m");
  }
  if (!(edge_overhang >= 0 && edge_overhang < 1)) fail("edge_overhang must be in [0, 1)");
  if (!(min_visible_fraction > 0 && min_visible_fraction <= 1)) {
    fail("min_visible_fraction must be in (0, 1]");
  }
  if (!(min_exposure_factor > 0 && max_exposure_factor >= min_exposure_factor)) {
    fail("need 0 < min_exposure_factor <= max_exposure_factor");
  }
  if (!(max_read_noise_std >= 0) || !(max_rotation_rad_s >= 0) || max_distractors < 0) {
    fail("noise, rotation and distractor limits must be >= 0");
  }
}

nlohmann::json DatasetParams::ToJson() const {
  return {{"seed", seed},
          {"count", count},
          {"width_px", width_px},
          {"height_px", height_px},
          {"hfov_deg", hfov_deg},
          {"negative_tenths", negative_tenths},
          {"max_balloons", max_balloons},
          {"min_range_m", min_range_m},
          {"max_range_m", max_range_m},
          {"min_diameter_m", min_diameter_m},
          {"max_diameter_m", max_diameter_m},
          {"edge_overhang", edge_overhang},
          {"min_visible_fraction", min_visible_fraction},
          {"min_box_px", min_box_px},
          {"max_distractors", max_distractors},
          {"same_colour_distractor_chance", same_colour_distractor_chance},
          {"min_exposure_factor", min_exposure_factor},
          {"max_exposure_factor", max_exposure_factor},
          {"max_read_noise_std", max_read_noise_std},
          {"max_rotation_rad_s", max_rotation_rad_s}};
}

}  // namespace talon::tools
