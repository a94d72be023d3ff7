#include "nodes/leaves/polygon_text.hpp"

#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "bt/core/errors.hpp"

namespace talon::nodes {
namespace {

std::string_view Trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t'))
    text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t'))
    text.remove_suffix(1);
  return text;
}

double ParseNumber(std::string_view text, std::string_view vertex) {
  text = Trim(text);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    throw bt::RuntimeError("polygon vertex '" + std::string(vertex) +
                           "' is not two numbers 'x,y' in metres");
  }
  return value;
}

}  // namespace

control::ConvexPolygon ParsePolygonText(std::string_view text) {
  std::vector<Eigen::Vector2d> corners_W;
  while (!Trim(text).empty()) {
    const std::size_t end = text.find(';');
    const std::string_view vertex = Trim(text.substr(0, end));
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    if (vertex.empty()) continue;
    const std::size_t comma = vertex.find(',');
    if (comma == std::string_view::npos) {
      throw bt::RuntimeError("polygon vertex '" + std::string(vertex) +
                             "' is not two numbers 'x,y' in metres");
    }
    corners_W.emplace_back(ParseNumber(vertex.substr(0, comma), vertex),
                           ParseNumber(vertex.substr(comma + 1), vertex));
  }
  try {
    return control::ConvexPolygon(std::move(corners_W));
  } catch (const std::invalid_argument& error) {
    throw bt::RuntimeError(std::string("search area: ") + error.what());
  }
}

std::string FormatPolygonText(const control::ConvexPolygon& polygon) {
  std::string text;
  char corner[64];
  for (const Eigen::Vector2d& p_W : polygon.corners_W()) {
    std::snprintf(corner, sizeof corner, "%s%.2f,%.2f", text.empty() ? "" : "; ", p_W.x(), p_W.y());
    text += corner;
  }
  return text;
}

}  // namespace talon::nodes
