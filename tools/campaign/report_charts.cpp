#include "tools/campaign/report_charts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bt/xml/palette_writer.hpp"
#include "tools/campaign/campaign_statistics.hpp"

namespace talon::tools {
namespace {

constexpr int kWidth_px = 560;
constexpr int kHeight_px = 220;
constexpr int kLeft_px = 48;
constexpr int kBottom_px = 36;
constexpr int kTop_px = 12;
constexpr int kRight_px = 12;
const char* const kSeriesColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};

std::string Number(double value, const char* format = "%.4g") {
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string Text(double x, double y, const std::string& text, const char* anchor = "middle") {
  return "<text x=\"" + Number(x, "%.1f") + "\" y=\"" + Number(y, "%.1f") + "\" text-anchor=\"" +
         anchor + "\">" + bt::EscapeXml(text) + "</text>";
}

std::string Line(double x1, double y1, double x2, double y2, const std::string& colour) {
  return "<line x1=\"" + Number(x1, "%.1f") + "\" y1=\"" + Number(y1, "%.1f") + "\" x2=\"" +
         Number(x2, "%.1f") + "\" y2=\"" + Number(y2, "%.1f") + "\" stroke=\"" + colour + "\"/>";
}

std::string SvgOpen() {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(kWidth_px) +
         "\" height=\"" + std::to_string(kHeight_px) + "\" viewBox=\"0 0 " +
         std::to_string(kWidth_px) + " " + std::to_string(kHeight_px) +
         "\" font-size=\"11\" font-family=\"sans-serif\">";
}

/// Plot-area coordinates: x in [x_low, x_high] and y in [0, y_high] onto pixels.
struct Axes {
  double x_low = 0.0;
  double x_high = 1.0;
  double y_high = 1.0;
  double X(double x) const {
    return kLeft_px + (x - x_low) / (x_high - x_low) * (kWidth_px - kLeft_px - kRight_px);
  }
  double Y(double y) const {
    return kHeight_px - kBottom_px - y / y_high * (kHeight_px - kBottom_px - kTop_px);
  }
};

std::string Frame(const Axes& axes, const std::string& x_label, const std::string& y_label) {
  std::string svg = Line(axes.X(axes.x_low), axes.Y(0), axes.X(axes.x_high), axes.Y(0), "#444");
  svg += Line(axes.X(axes.x_low), axes.Y(0), axes.X(axes.x_low), axes.Y(axes.y_high), "#444");
  svg += Text((axes.X(axes.x_low) + axes.X(axes.x_high)) / 2, kHeight_px - 4, x_label);
  svg += "<text x=\"12\" y=\"" + Number(axes.Y(axes.y_high / 2), "%.1f") +
         "\" text-anchor=\"middle\" transform=\"rotate(-90 12 " +
         Number(axes.Y(axes.y_high / 2), "%.1f") + ")\">" + bt::EscapeXml(y_label) + "</text>";
  return svg;
}

}  // namespace

HistogramBins NiceBins(const std::vector<double>& values, int target) {
  HistogramBins bins;
  if (values.empty()) return bins;
  const auto [min_it, max_it] = std::minmax_element(values.begin(), values.end());
  if (*max_it - *min_it < 1e-9) return {std::floor(*min_it), 1.0, 1};  // One value: one bin.
  const double span = *max_it - *min_it;
  const double raw = span / std::max(1, target);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  bins.width = power;
  for (const double step : {1.0, 2.0, 5.0, 10.0}) {
    bins.width = step * power;
    if (bins.width >= raw) break;
  }
  bins.low = std::floor(*min_it / bins.width) * bins.width;
  bins.count = std::max(1, static_cast<int>(std::ceil((*max_it - bins.low) / bins.width)));
  if (bins.low + bins.count * bins.width <= *max_it) ++bins.count;
  return bins;
}

std::vector<int> BinCounts(const std::vector<double>& values, const HistogramBins& bins) {
  std::vector<int> counts(bins.count, 0);
  for (const double value : values) {
    const int index = static_cast<int>(std::floor((value - bins.low) / bins.width));
    ++counts[std::clamp(index, 0, bins.count - 1)];
  }
  return counts;
}

std::string HistogramSvg(const std::vector<double>& values, const HistogramBins& bins,
                         int max_count, const std::string& unit) {
  const std::vector<int> counts = BinCounts(values, bins);
  const Axes axes{bins.low, bins.low + bins.count * bins.width, std::max(1.0, 1.0 * max_count)};
  std::string svg = SvgOpen() + Frame(axes, unit, "runs");
  for (int i = 0; i < bins.count; ++i) {
    const double x0 = axes.X(bins.low + i * bins.width);
    const double x1 = axes.X(bins.low + (i + 1) * bins.width);
    const double y = axes.Y(counts[i]);
    if (counts[i] > 0) {
      svg += "<rect x=\"" + Number(x0 + 0.5, "%.1f") + "\" y=\"" + Number(y, "%.1f") +
             "\" width=\"" + Number(std::max(0.5, x1 - x0 - 1.0), "%.1f") + "\" height=\"" +
             Number(axes.Y(0) - y, "%.1f") + "\" fill=\"#1f77b4\"><title>" +
             Number(bins.low + i * bins.width) + "-" + Number(bins.low + (i + 1) * bins.width) +
             " " + bt::EscapeXml(unit) + ": " + std::to_string(counts[i]) + "</title></rect>";
    }
  }
  const int label_every = std::max(1, bins.count / 8);
  for (int i = 0; i <= bins.count; i += label_every) {
    svg +=
        Text(axes.X(bins.low + i * bins.width), axes.Y(0) + 14, Number(bins.low + i * bins.width));
  }
  svg += Text(kLeft_px - 4, axes.Y(axes.y_high) + 4, std::to_string(max_count), "end");
  svg += Text(kLeft_px - 4, axes.Y(0) + 4, "0", "end");
  return svg + "</svg>";
}

std::string RateAgainstWindSvg(const std::vector<std::string>& names,
                               const std::vector<std::vector<RatePoint>>& series) {
  double low = 1e300;
  double high = -1e300;
  for (const auto& points : series) {
    for (const RatePoint& point : points) {
      low = std::min(low, point.wind_m_s);
      high = std::max(high, point.wind_m_s);
    }
  }
  if (low > high) return "";
  // A single wind speed still gets an x axis a metre a second either side.
  const Axes axes{std::max(0.0, low - 1.0), high + 1.0, 100.0};
  std::string svg = SvgOpen() + Frame(axes, "mean wind speed, m/s", "success, %");
  for (double wind = std::ceil(axes.x_low); wind <= axes.x_high; wind += 1.0)
    svg += Text(axes.X(wind), axes.Y(0) + 14, Number(wind));
  for (const int percent : {0, 50, 100})
    svg += Text(kLeft_px - 4, axes.Y(percent) + 4, std::to_string(percent), "end");
  const double spread_px = series.size() > 1 ? 6.0 : 0.0;  // Side by side, not on top.
  for (std::size_t s = 0; s < series.size(); ++s) {
    const std::string colour = kSeriesColours[s % std::size(kSeriesColours)];
    const double offset = (s - (series.size() - 1) / 2.0) * spread_px;
    for (const RatePoint& point : series[s]) {
      const ProportionInterval interval = WilsonInterval(point.successes, point.runs);
      const double x = axes.X(point.wind_m_s) + offset;
      const double rate = point.runs > 0 ? 100.0 * point.successes / point.runs : 0.0;
      svg += Line(x, axes.Y(100 * interval.low), x, axes.Y(100 * interval.high), colour);
      svg += "<circle cx=\"" + Number(x, "%.1f") + "\" cy=\"" + Number(axes.Y(rate), "%.1f") +
             "\" r=\"3.5\" fill=\"" + colour + "\"><title>" + bt::EscapeXml(names[s]) + ": " +
             std::to_string(point.successes) + "/" + std::to_string(point.runs) + " at " +
             Number(point.wind_m_s) + " m/s</title></circle>";
    }
    svg += "<g fill=\"" + colour + "\">" +
           Text(kWidth_px - kRight_px, kTop_px + 12 + 13.0 * s, names[s], "end") + "</g>";
  }
  return svg + "</svg>";
}

}  // namespace talon::tools
