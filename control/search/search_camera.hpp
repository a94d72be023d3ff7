#pragma once

namespace talon::control {

/// The forward-looking search camera as the lawn-mower needs it. Flying along a lane, the
/// camera sees a wedge of half-angle hfov/2 out to the detection range, so everything
/// within R * sin(hfov/2) of the lane on either side passes through the view:
/// swath = 2 * R * sin(min(hfov/2, 90 deg)), and lanes are a swath apart less an overlap.
/// R is the stated detection range, capped by resolution: a balloon of target_diameter_m
/// spans at least min_target_px pixels out to target_diameter_m * f / min_target_px.
struct SearchCamera {
  int width_px = 640;
  int height_px = 480;
  double hfov_rad = 1.5707963267948966;  ///< 90 degrees.
  double detection_range_m = 10.0;
  double target_diameter_m = 0.45;  ///< MBZIRC balloon.
  double min_target_px = 8.0;       ///< 0 disables the resolution cap.
  double overlap_fraction = 0.1;    ///< Share of the swath flown twice, for margin.

  /// Throws std::invalid_argument, naming the field, on a value out of range.
  void Validate() const;

  /// Pinhole focal length from the horizontal field of view: f = (width / 2) / tan(hfov / 2).
  double FocalLength_px() const;

  /// The detection range after the resolution cap.
  double EffectiveRange_m() const;

  /// Width of ground swept by the view wedge along a straight lane.
  double SwathWidth_m() const;

  /// swath * (1 - overlap_fraction).
  double LaneSpacing_m() const;
};

}  // namespace talon::control
