#pragma once

#include <tinyxml2.h>

#include <Eigen/Core>
#include <initializer_list>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "sim/colour.hpp"
#include "sim/drawn_value.hpp"

namespace talon::sim {

/// Reads typed, range-checked attributes from a scenario's XML elements, and throws a
/// ScenarioError with file and line for anything it cannot accept: an unknown element or
/// attribute (naming the nearest valid one), a value that does not parse or is out of range.
///
/// Once SetDraws has given it a generator, a number may instead be a distribution drawn from
/// it: "A..B" (uniform on [A, B]) or "normal(M, S)" (Gaussian, redrawn until it falls in the
/// attribute's range). Whole numbers (Integer) never take a distribution.
class XmlReader {
 public:
  explicit XmlReader(std::string file) : file_(std::move(file)) {}

  /// From now on distributions draw from `draws` and are recorded in `drawn`; both must
  /// outlive the reader.
  void SetDraws(std::mt19937_64* draws, std::vector<DrawnValue>* drawn) {
    draws_ = draws;
    drawn_ = drawn;
  }

  /// Rejects attributes of `element` not in `allowed`.
  void CheckAttributes(const tinyxml2::XMLElement& element,
                       std::initializer_list<std::string_view> allowed) const;
  /// Rejects child elements of `element` not in `allowed`.
  void CheckChildren(const tinyxml2::XMLElement& element,
                     std::initializer_list<std::string_view> allowed) const;

  /// A number in [min, max]; `fallback` when the attribute is absent.
  double Number(const tinyxml2::XMLElement& element, const char* name, double fallback, double min,
                double max) const;
  /// A number in [min, max] that may not be a distribution (a requirement, not a condition).
  double FixedNumber(const tinyxml2::XMLElement& element, const char* name, double fallback,
                     double min, double max) const;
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
  double Parse(const tinyxml2::XMLElement& element, const char* name, double min, double max,
               bool allow_distribution) const;
  double ParseOne(const tinyxml2::XMLElement& element, const char* name, std::string_view text,
                  double min, double max) const;
  double Draw(const tinyxml2::XMLElement& element, const char* name, std::string_view text,
              double min, double max) const;

  std::string file_;
  std::mt19937_64* draws_ = nullptr;
  std::vector<DrawnValue>* drawn_ = nullptr;
};

}  // namespace talon::sim
