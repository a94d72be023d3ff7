#pragma once

#include <string>
#include <string_view>

#include "control/geometry/convex_polygon.hpp"

namespace talon::nodes {

/// Parses a polygon typed in a port: vertices "x,y" in metres, separated by ';', counter-
/// clockwise or clockwise ("0,0; 50,0; 50,40; 0,40"). Throws bt::RuntimeError saying what
/// is wrong (a bad number, fewer than three vertices, not convex).
control::ConvexPolygon ParsePolygonText(std::string_view text);

/// The text ParsePolygonText reads back: "x,y; x,y; ..." with centimetres kept.
std::string FormatPolygonText(const control::ConvexPolygon& polygon);

}  // namespace talon::nodes
