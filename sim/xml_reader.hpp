#pragma once

#include <tinyxml2.h>

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "sim/colour.hpp"

namespace talon::sim {

/// Reads typed, range-checked attributes from a scenario's XML elements, and throws a
/// ScenarioError with file and line for anything it cannot accept: an unknown element or
/// attribute (naming the nearest valid one), a value that does not parse or is out of range.
class XmlReader {
 public:
  explicit XmlReader(std::string file) : file_(std::move(file)) {}

  /// Rejects attributes of `element` not in `allowed`.
  void CheckAttributes(const tinyxml2::XMLElement& element,
                       std::initializer_list<std::string_view> allowed) const;
  /// Rejects child elements of `element` not in `allowed`.
  void CheckChildren(const tinyxml2::XMLElement& element,
                     std::initializer_list<std::string_view> allowed) const;

  /// A number in [min, max]; `fallback` when the attribute is absent.
  double Number(const tinyxml2::XMLElement& element, const char* name, double fallback, double min,
                double max) const;
  int Integer(const tinyxml2::XMLElement& element, const char* name, int fallback, int min,
              int max) const;
  bool Boolean(const tinyxml2::XMLElement& element, const char* name, bool fallback) const;
  std::string Text(const tinyxml2::XMLElement& element, const char* name,
                   const std::string& fallback) const;
  /// "#rrggbb" or one of: red, green, blue, yellow, orange, white, black, purple.
  Colour ColourValue(const tinyxml2::XMLElement& element, const char* name,
                     const Colour& fallback) const;
  /// One of `choices`, naming the nearest on a mismatch.
  std::string Choice(const tinyxml2::XMLElement& element, const char* name,
                     const std::string& fallback, const std::vector<std::string>& choices) const;

  /// Throws a ScenarioError at the element's line.
  [[noreturn]] void Fail(const tinyxml2::XMLElement& element, const std::string& what) const;
  const std::string& file() const { return file_; }

  /// The candidate closest to `name` by edit distance (for "did you mean" hints).
  static std::string Nearest(std::string_view name, const std::vector<std::string>& candidates);

 private:
  std::string file_;
};

}  // namespace talon::sim
