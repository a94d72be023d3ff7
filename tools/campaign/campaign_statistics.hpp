#pragma once

#include <cstdint>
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

/// P(X <= k) for X ~ Binomial(n, 1/2): sum over i = 0..k of C(n, i) / 2^n. Summed from the
/// largest term down in logarithms (lgamma), so it neither overflows for large n nor loses the
/// small tail: b = 1 of n = 10 gives (1 + 10) / 1024 = 0.010742.
double BinomialHalfLowerTail(int k, int n);

/// The exact (binomial) two-sided McNemar test of paired successes: `b` pairs where only the
/// first succeeded, `c` where only the second did. Under "no difference" each discordant pair
/// goes either way with probability 1/2, so p = min(1, 2 P(X <= min(b, c))) with
/// X ~ Binomial(b + c, 1/2). b = 1, c = 9: 2 * 11 / 1024 = 0.0215. No discordant pair: 1.
double ExactMcNemarP(int b, int c);

/// A two-sided interval on a value (not a proportion), in the value's units.
struct ValueInterval {
  double low = 0.0;
  double high = 0.0;
};

/// The percentile bootstrap 95 % interval on the median of `values`: `resamples` times, draw
/// values.size() values with replacement, take their median (Quantile 0.5); the interval is
/// the 2.5th and 97.5th percentiles (Quantile) of those medians. The draws come from
/// std::mt19937_64 seeded with `seed` (its output is fixed by the C++ standard, unlike the
/// standard distributions'), indices by rejection so none is favoured: the same inputs give
/// the same interval on every host. None when `values` is empty.
std::optional<ValueInterval> BootstrapMedianInterval95(const std::vector<double>& values,
                                                       int resamples, std::uint64_t seed);

}  // namespace talon::tools
