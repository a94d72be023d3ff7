#include "sim/convex_fill.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "perception/cpu/cpu_features.hpp"
#include "sim/check.hpp"
#include "sim/level_blend.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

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

#if defined(__x86_64__)
// FillSpan with AVX-512: 64 pixels of the pattern are three 64-byte registers, permuted from its
// first pixel; a span is their stores, the last ones masked to its end.
__attribute__((target("avx512f,avx512bw,avx512vbmi"))) inline void FillSpanAvx512(
    const std::uint8_t* pattern, int pixels, std::uint8_t* pixel) {
  alignas(64) static constexpr auto kChannel = [] {
    std::array<std::uint8_t, 3 * 64> channel{};
    for (std::size_t i = 0; i < channel.size(); ++i)
      channel[i] = static_cast<std::uint8_t>(i % 3);
    return channel;
  }();
  const __m512i colour = _mm512_maskz_loadu_epi8(0x7, pattern);
  const __m512i p0 =
      _mm512_maskz_permutexvar_epi8(~__mmask64{0}, _mm512_load_si512(kChannel.data()), colour);
  const __m512i p1 =
      _mm512_maskz_permutexvar_epi8(~__mmask64{0}, _mm512_load_si512(kChannel.data() + 64), colour);
  const __m512i p2 = _mm512_maskz_permutexvar_epi8(
      ~__mmask64{0}, _mm512_load_si512(kChannel.data() + 128), colour);
  int bytes = 3 * pixels;
  for (; bytes >= 192; bytes -= 192, pixel += 192) {
    _mm512_storeu_si512(pixel, p0);
    _mm512_storeu_si512(pixel + 64, p1);
    _mm512_storeu_si512(pixel + 128, p2);
  }
  const auto first = [](int n) -> __mmask64 {
    return n >= 64 ? ~__mmask64{0} : n <= 0 ? 0 : (__mmask64{1} << n) - 1;
  };
  _mm512_mask_storeu_epi8(pixel, first(bytes), p0);
  if (bytes > 64) _mm512_mask_storeu_epi8(pixel + 64, first(bytes - 64), p1);
  if (bytes > 128) _mm512_mask_storeu_epi8(pixel + 128, first(bytes - 128), p2);
}

#endif

// A convex polygon's rows [v_begin, v_end) and, on each, the columns [u_begin, u_end) whose
// pixel centres it holds.
class ConvexRows {
 public:
  ConvexRows(const cv::Mat& image, std::span<const Eigen::Vector2d> vertices_px)
      : cols_(image.cols) {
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
    v_begin = std::max(0, static_cast<int>(std::ceil(std::max(y_min, -kLimit_px))));
    v_end = std::min(image.rows, static_cast<int>(std::ceil(std::min(y_max, kLimit_px))));
    for (std::size_t i = 0; i < count && edge_count_ < edges_.size(); ++i) {
      const Eigen::Vector2d& a = vertices_px[i];
      const Eigen::Vector2d& b = vertices_px[(i + 1) % count];
      if (a.y() == b.y()) continue;
      const double slope = (b.x() - a.x()) / (b.y() - a.y());
      edges_[edge_count_++] = {std::min(a.y(), b.y()), std::max(a.y(), b.y()),
                               a.x() - a.y() * slope, slope};
    }
    TALON_SIM_CHECK(edge_count_ < edges_.size());
  }

  int v_begin = 0;
  int v_end = 0;

  // Inlined into the vector fills, whose target the compiler would not otherwise inline into.
  __attribute__((always_inline)) inline std::pair<int, int> Columns(int v) const {
    // A convex polygon's row crosses two edges; the half-open test counts a vertex once. An
    // edge off the row offers the bounds themselves, so the loop has no branch to mispredict.
    double x_lo = kLimit_px;
    double x_hi = -kLimit_px;
    for (std::size_t i = 0; i < edge_count_; ++i) {
      const Edge& e = edges_[i];
      const bool on_row = (v >= e.y_lo) & (v < e.y_hi);
      const double x = e.x0 + v * e.slope;
      x_lo = std::min(x_lo, on_row ? x : kLimit_px);
      x_hi = std::max(x_hi, on_row ? x : -kLimit_px);
    }
    // Columns whose centre u has x_lo <= u < x_hi.
    return {std::max(0, static_cast<int>(std::ceil(std::max(x_lo, -kLimit_px)))),
            std::min(cols_, static_cast<int>(std::ceil(std::min(x_hi, kLimit_px))))};
  }

 private:
  // Each edge that is not flat, as the rows it crosses and its x on row v: x0 + v * slope.
  struct Edge {
    double y_lo, y_hi, x0, slope;
  };
  std::array<Edge, 32> edges_;
  std::size_t edge_count_ = 0;
  int cols_ = 0;
};

// Calls span(row, u_begin, u_end) for each row of the image, with the columns [u_begin, u_end)
// whose pixel centres the convex polygon holds.
template <class Span>
void ForEachSpan(const cv::Mat& image, std::span<const Eigen::Vector2d> vertices_px, Span span) {
  const ConvexRows rows(image, vertices_px);
  for (int v = rows.v_begin; v < rows.v_end; ++v) {
    const auto [u_begin, u_end] = rows.Columns(v);
    if (u_begin < u_end) span(v, u_begin, u_end);
  }
}

#if defined(__x86_64__)
// FillConvexPolygon with every span in AVX-512 stores, the row loop compiled for them.
__attribute__((target("avx512f,avx512bw,avx512vbmi"))) void FillConvexPolygonAvx512(
    cv::Mat& image, std::span<const Eigen::Vector2d> vertices_px, const std::uint8_t* pattern) {
  const ConvexRows rows(image, vertices_px);
  for (int v = rows.v_begin; v < rows.v_end; ++v) {
    const auto [u_begin, u_end] = rows.Columns(v);
    if (u_begin < u_end) {
      FillSpanAvx512(pattern, u_end - u_begin, image.ptr<std::uint8_t>(v) + 3 * u_begin);
    }
  }
}
#endif

}  // namespace

void FillConvexPolygon(cv::Mat& image, std::span<const Eigen::Vector2d> vertices_px,
                       const cv::Scalar& colour) {
  // The colour once, then doubled: a conversion a byte costs more than a small polygon's fill.
  static_assert(kPatternPixels == 16);
  std::array<std::uint8_t, 3 * kPatternPixels> pattern;
  for (int c = 0; c < 3; ++c)
    pattern[c] = cv::saturate_cast<std::uint8_t>(colour[c]);
  std::memcpy(pattern.data() + 3, pattern.data(), 3);
  std::memcpy(pattern.data() + 6, pattern.data(), 6);
  std::memcpy(pattern.data() + 12, pattern.data(), 12);
  std::memcpy(pattern.data() + 24, pattern.data(), 24);
#if defined(__x86_64__)
  if (perception::HasAvx512Vbmi()) {
    FillConvexPolygonAvx512(image, vertices_px, pattern.data());
    return;
  }
#endif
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
