#pragma once

namespace talon::sim {

/// An sRGB colour, 0 to 255 per channel (written "#rrggbb" in scenarios).
struct Colour {
  int r = 0;
  int g = 0;
  int b = 0;

  friend bool operator==(const Colour&, const Colour&) = default;
};

}  // namespace talon::sim
