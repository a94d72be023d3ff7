#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bt/blackboard/value.hpp"

namespace talon::bt {

/// What values a port accepts beyond what its type parses: numeric bounds, each inclusive or
/// exclusive, and for enum-like text ports a list of allowed values. One object serves both
/// checks, so a tree hears the same words either way: the loader checks literals (and
/// defaults) before the first tick, and Input<T> checks blackboard values when a node reads
/// them. Declared by chaining on a port: `InputPort<double>(kSpeed, "2.0", "...").Positive()`.
struct PortConstraint {
  struct Bound {
    double value = 0.0;
    /// True for `>` and `<`, false for `>=` and `<=`.
    bool exclusive = false;
  };

  std::optional<Bound> minimum;
  std::optional<Bound> maximum;
  /// Empty: any value. Compared with the value's text form, exactly.
  std::vector<std::string> allowed;

  bool empty() const { return !minimum && !maximum && allowed.empty(); }
  bool has_bounds() const { return minimum || maximum; }

  /// A bounded number must also be finite: NaN compares false with everything, and an
  /// infinite speed or timeout is a typo rather than a setting.
  bool Admits(double value) const;
  bool Admits(std::string_view text) const;
  /// Numbers against the bounds, anything with a text form against `allowed`.
  bool Admits(const Value& value) const;

  /// "> 0", ">= 0 and <= 180", "one of 'a', 'b'": what a palette and `talon nodes` show.
  std::string ToString() const;
  /// Reads ToString's form back (a palette's metadata); false with `error` set otherwise.
  static bool Parse(std::string_view text, PortConstraint& out, std::string& error);
  /// "must be > 0, got -2": the end of every message about a value Admits rejects.
  std::string Violation(const Value& value) const;
};

}  // namespace talon::bt
