#include "sim/convex_fill.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "sim/check.hpp"
#include "sim/level_blend.hpp"

namespace talon::sim {
namespace {

// Rows are filled by copies from a strip of the colour this many pixels long.
constexpr int kPatternPixels = 16;
// Far-off vertices are clamped so the row and column arithmetic stays in int.
constexpr double kLimit_px = 1e6;

// pixels copies of the pattern's first pixel from pixel on. Every copy has a fixed size, so it
// compiles to a few vector moves (a variable-length memcpy becomes a rep movs, which costs more to
// start than these spans take to fill).
void FillSpan(const std::uint8_t* pattern, int pixels, std::uint8_t* pixel) {
  for (; pixels >= kPatternPixels; pixels -= kPatternPixels, pixel += 3 * kPatternPixels)
    std::memcpy(pixel, pattern, 3 * kPatternPixels);
  for (int chunk = kPatternPixels / 2; chunk >= 1; chunk /= 2) {
    if (pixels < chunk) continue;
    std::memcpy(pixel, pattern, static_cast<std::size_t>(3 * chunk));
    pixel += 3 * chunk;
    pixels -= chunk;
  }
}

// Calls span(row, u_begin, u_end) for each row of the image, with the columns [u_begin, u_end)
// whose pixel centres the convex polygon holds.
template <class Span>
void ForEachSpan(const cv::Mat& image, std::span<const Eigen::Vector2d> vertices_px, Span span) {
  TALON_SIM_CHECK(image.type() == CV_8UC3);
  const std::size_t count = vertices_px.size();
  if (count < 3) return;
  double y_min = kLimit_px;
  double y_max = -kLimit_px;
  for (const Eigen::Vector2d& p : vertices_px) {
    TALON_SIM_CHECK(p.allFinite());
    y_min = std::min(y_min, p.y());
    y_max = std::max(y_max, p.y());
  }
  // Rows whose centre v has y_min <= v < y_max.
  const int v_begin = std::max(0, static_cast<int>(std::ceil(std::max(y_min, -kLimit_px))));
  const int v_end = std::min(image.rows, static_cast<int>(std::ceil(std::min(y_max, kLimit_px))));
  // Each edge that is not flat, as the rows it crosses and its x on row v: x0 + v * slope.
  struct Edge {
    double y_lo, y_hi, x0, slope;
  };
  std::array<Edge, 32> edges;
  std::size_t edge_count = 0;
  for (std::size_t i = 0; i < count && edge_count < edges.size(); ++i) {
    const Eigen::Vector2d& a = vertices_px[i];
    const Eigen::Vector2d& b = vertices_px[(i + 1) % count];
    if (a.y() == b.y()) continue;
    const double slope = (b.x() - a.x()) / (b.y() - a.y());
    edges[edge_count++] = {std::min(a.y(), b.y()), std::max(a.y(), b.y()), a.x() - a.y() * slope,
                           slope};
  }
  TALON_SIM_CHECK(edge_count < edges.size());
  for (int v = v_begin; v < v_end; ++v) {
    // A convex polygon's row crosses two edges; the half-open test counts a vertex once.
    double x_lo = kLimit_px;
    double x_hi = -kLimit_px;
    for (std::size_t i = 0; i < edge_count; ++i) {
      const Edge& e = edges[i];
      if (v < e.y_lo || v >= e.y_hi) continue;
      const double x = e.x0 + v * e.slope;
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
    }
    // Columns whose centre u has x_lo <= u < x_hi.
    const int u_begin = std::max(0, static_cast<int>(std::ceil(std::max(x_lo, -kLimit_px))));
    const int u_end = std::min(image.cols, static_cast<int>(std::ceil(std::min(x_hi, kLimit_px))));
    if (u_begin < u_end) span(v, u_begin, u_end);
  }
}

}  // namespace

void FillConvexPolygon(cv::Mat& image, std::span<const Eigen::Vector2d> vertices_px,
                       const cv::Scalar& colour) {
  std::array<std::uint8_t, 3 * kPatternPixels> pattern;
  for (int i = 0; i < kPatternPixels; ++i) {
    for (int c = 0; c < 3; ++c)
      pattern[3 * i + c] = cv::saturate_cast<std::uint8_t>(colour[c]);
  }
  ForEachSpan(image, vertices_px, [&](int v, int u_begin, int u_end) {
    FillSpan(pattern.data(), u_end - u_begin, image.ptr<std::uint8_t>(v) + 3 * u_begin);
  });
}

void BlendConvexPolygon(cv::Mat& image, std::span<const Eigen::Vector2d> vertices_px, int level,
                        int alpha) {
  TALON_SIM_CHECK(level >= 0 && level <= 255 && alpha >= 0 && alpha <= 256);
  ForEachSpan(image, vertices_px, [&](int v, int u_begin, int u_end) {
    BlendTowardsLevel(level, alpha, image.ptr<std::uint8_t>(v) + 3 * u_begin,
                      3 * (u_end - u_begin));
  });
}

}  // namespace talon::sim
