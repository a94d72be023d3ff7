#include "perception/detection/colour_class_spec.hpp"

#include <stdexcept>

namespace talon::perception {

ColourClassSpec ColourClassSpec::Preset(const std::string& name) {
  ColourClassSpec spec;
  spec.name = name;
  if (name == "red") {
    // Hue wraps at 180 in OpenCV's 8-bit HSV, so red is two ranges.
    spec.hsv_ranges = {{0, 10, 110, 255, 60, 255}, {168, 180, 110, 255, 60, 255}};
  } else if (name == "green") {
    // Down to value 25: a balloon lit from behind shows its shadowed side, a third as bright.
    spec.hsv_ranges = {{38, 88, 90, 255, 25, 255}};
  } else if (name == "white") {
    // A threshold alone cannot split a white balloon from a pale sky: the blue-excess cue,
    // local contrast and the sky check do the rest.
    spec.hsv_ranges = {{0, 180, 0, 45, 165, 255}};
    spec.max_blue_excess = 14;
    spec.min_local_contrast = 20;
    spec.min_sky_blue_contrast = 10;
  } else {
    throw std::invalid_argument("ColourClassSpec::Preset: unknown colour '" + name +
                                "', expected one of red, green, white");
  }
  return spec;
}

}  // namespace talon::perception
