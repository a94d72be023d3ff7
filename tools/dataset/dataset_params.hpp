#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

namespace talon::tools {

/// What `talon dataset` draws from, and how much of it. Every random choice of image i is
/// made from (seed, i) alone, so a data set is reproduced from these fields and an image can
/// be remade (or skipped on resume) without drawing the ones before it.
struct DatasetParams {
  std::uint64_t seed = 1;
  int count = 1000;
  int width_px = 640;  ///< the forward camera's image
  int height_px = 480;
  double hfov_deg = 90.0;
  /// Images i with i % 10 < negative_tenths hold no balloon: a fixed share (not a drawn one),
  /// so even a ten-image set has its negatives. 3: 30 %.
  int negative_tenths = 3;
  int max_balloons = 3;
  double min_range_m = 1.5;  ///< balloon centre from the camera, drawn log-uniform
  double max_range_m = 25.0;
  double min_diameter_m = 0.3;  ///< MBZIRC balloons are about 0.45 m
  double max_diameter_m = 0.6;
  /// Balloon centres are drawn over the image grown by this fraction on each side, so some
  /// balloons are cut by the frame's edge.
  double edge_overhang = 0.15;
  /// A balloon is labelled when at least this fraction of its box is inside the image and
  /// the visible part is at least min_box_px wide and high; one less visible is not kept in
  /// the scene at all (it would be an unlabelled balloon).
  double min_visible_fraction = 0.3;
  double min_box_px = 3.0;
  int max_distractors = 3;
  /// Chance that a distractor takes a balloon's colour (same-colour clutter).
  double same_colour_distractor_chance = 0.5;
  /// Exposure as a multiple of the reference, drawn log-uniform (under- and over-exposure).
  double min_exposure_factor = 0.45;
  double max_exposure_factor = 2.2;
  double max_read_noise_std = 5.0;
  /// Camera rotation rate during the exposure, uniform per axis (motion blur).
  double max_rotation_rad_s = 1.5;

  /// Throws std::invalid_argument naming the first bad field.
  void Validate() const;
  /// Every field, for manifest.json.
  nlohmann::json ToJson() const;
};

}  // namespace talon::tools
