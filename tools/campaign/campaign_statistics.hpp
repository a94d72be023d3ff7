#pragma once

#include <optional>
#include <vector>

namespace talon::tools {

/// A two-sided interval on a proportion, both ends in [0, 1].
struct ProportionInterval {
  double low = 0.0;
  double high = 1.0;
};

/// z for a two-sided 95 % normal interval: the 0.975 quantile of the standard normal.
inline constexpr double kZ95 = 1.959963984540054;

/// The Wilson score interval on `successes` of `trials`, closed form:
///   p = s / n, centre = (p + z^2 / (2n)) / (1 + z^2 / n),
///   half = z / (1 + z^2 / n) * sqrt(p (1 - p) / n + z^2 / (4 n^2)).
/// Unlike p +- z sqrt(p (1 - p) / n) it stays inside [0, 1] and is not zero-width at 0 or n
/// successes. No trials: [0, 1].
ProportionInterval WilsonInterval(int successes, int trials, double z = kZ95);

/// The q-quantile (0 <= q <= 1) of `values` by linear interpolation between order statistics
/// (Hyndman and Fan type 7, numpy's default): h = (n - 1) q, x[floor h] + (h - floor h) *
/// (x[floor h + 1] - x[floor h]) on the sorted values. None when `values` is empty.
std::optional<double> Quantile(std::vector<double> values, double q);

}  // namespace talon::tools
