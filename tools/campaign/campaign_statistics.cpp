#include "tools/campaign/campaign_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace talon::tools {

ProportionInterval WilsonInterval(int successes, int trials, double z) {
  if (trials <= 0) return {0.0, 1.0};
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::optional<double> Quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const double h = (static_cast<double>(values.size()) - 1.0) * std::clamp(q, 0.0, 1.0);
  const auto below = static_cast<std::size_t>(std::floor(h));
  if (below + 1 >= values.size()) return values.back();
  return values[below] + (h - static_cast<double>(below)) * (values[below + 1] - values[below]);
}

double BinomialHalfLowerTail(int k, int n) {
  if (n < 0 || k < 0) return 0.0;
  if (k >= n) return 1.0;
  // log C(n, i) - n log 2; the terms rise up to i = n / 2, so for k < n / 2 term k is the
  // largest and every other is a fraction of it: sum exp(term_i - term_k), then scale back.
  const auto log_term = [n](int i) {
    return std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
           n * std::log(2.0);
  };
  const int peak = std::min(k, n / 2);
  const double log_peak = log_term(peak);
  double sum = 0.0;
  for (int i = k; i >= 0; --i) {
    const double ratio = std::exp(log_term(i) - log_peak);
    sum += ratio;
    if (i < peak && ratio < 1e-18 * sum) break;  // The rest cannot change a double.
  }
  return std::min(1.0, sum * std::exp(log_peak));
}

double ExactMcNemarP(int b, int c) {
  if (b + c == 0) return 1.0;
  return std::min(1.0, 2.0 * BinomialHalfLowerTail(std::min(b, c), b + c));
}

namespace {

/// A uniform index in [0, n) from the generator's raw 64-bit output, by rejection of the
/// incomplete last block (std::uniform_int_distribution differs between standard libraries).
std::size_t UniformIndex(std::mt19937_64& rng, std::size_t n) {
  const std::uint64_t range = n;
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % range;
  for (;;) {
    const std::uint64_t draw = rng();
    if (draw < limit) return static_cast<std::size_t>(draw % range);
  }
}

}  // namespace

std::optional<ValueInterval> BootstrapMedianInterval95(const std::vector<double>& values,
                                                       int resamples, std::uint64_t seed) {
  if (values.empty() || resamples < 1) return std::nullopt;
  std::mt19937_64 rng(seed);
  std::vector<double> medians;
  medians.reserve(resamples);
  std::vector<double> draw(values.size());
  for (int r = 0; r < resamples; ++r) {
    for (double& value : draw)
      value = values[UniformIndex(rng, values.size())];
    medians.push_back(*Quantile(draw, 0.5));
  }
  return ValueInterval{*Quantile(medians, 0.025), *Quantile(medians, 0.975)};
}

}  // namespace talon::tools
