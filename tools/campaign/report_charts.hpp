#pragma once

#include <string>
#include <vector>

namespace talon::tools {

/// Equal-width bins over [low, low + count * width), shared by every tree's histogram so that
/// their bars line up. The width is 1, 2 or 5 times a power of ten, about `target` bins.
struct HistogramBins {
  double low = 0.0;
  double width = 1.0;
  int count = 1;
};
HistogramBins NiceBins(const std::vector<double>& values, int target = 20);

/// How many of `values` fall in each bin (the last bin takes its upper edge).
std::vector<int> BinCounts(const std::vector<double>& values, const HistogramBins& bins);

/// An inline SVG histogram (no script, no external style): bars of BinCounts, the x axis in
/// `unit`, the y axis scaled to `max_count` so several trees share one scale.
std::string HistogramSvg(const std::vector<double>& values, const HistogramBins& bins,
                         int max_count, const std::string& unit);

/// One point of success rate against wind: `successes` of `runs` at `wind_m_s`, drawn with its
/// Wilson 95 % interval.
struct RatePoint {
  double wind_m_s = 0.0;
  int successes = 0;
  int runs = 0;
};

/// An inline SVG of success rate (0-100 %) against wind speed, one series per tree, each
/// point with its Wilson 95 % interval as a vertical bar. `names` and `series` are parallel.
std::string RateAgainstWindSvg(const std::vector<std::string>& names,
                               const std::vector<std::vector<RatePoint>>& series);

}  // namespace talon::tools
