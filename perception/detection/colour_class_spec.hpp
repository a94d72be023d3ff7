#pragma once

#include <string>
#include <vector>

namespace talon::perception {

/// A box in OpenCV's 8-bit HSV space: h in [0, 180), s and v in [0, 255]; bounds inclusive.
struct HsvRange {
  double h_min = 0, h_max = 180;
  double s_min = 0, s_max = 255;
  double v_min = 0, v_max = 255;
};

/// How one balloon colour is told apart from everything else.
struct ColourClassSpec {
  std::string name;
  /// A pixel belongs to the class when it lies in any of these (red needs two: hue wraps).
  std::vector<HsvRange> hsv_ranges;
  /// Whiteness cue: blue minus red (0..255) must not exceed this, so pale-blue sky is not
  /// white. 255 disables the cue.
  double max_blue_excess = 255;
  /// Mean BGR distance between the blob and a ring just outside it must reach this
  /// (local contrast); 0 disables the check.
  double min_local_contrast = 0;
  /// Against sky (above the horizon, or with a sky-like ring when the horizon is unknown),
  /// the ring's blue excess must exceed the blob's by this much; 0 disables the check.
  double min_sky_blue_contrast = 0;

  /// Presets for MBZIRC balloons: "red", "green", "white". Throws std::invalid_argument
  /// naming the valid presets for any other name.
  static ColourClassSpec Preset(const std::string& name);
};

}  // namespace talon::perception
