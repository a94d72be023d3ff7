#pragma once

#include <string>

namespace talon::sim {

/// A value a scenario gave as a distribution ("0..6", "normal(3, 1)"), as drawn for its seed:
/// reports and traces say what a run was really flown in.
struct DrawnValue {
  std::string element;
  std::string attribute;
  std::string given;
  double value = 0.0;
  int line = 0;
};

}  // namespace talon::sim
