#include "perception/detection/colour_segmenter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "perception/cpu/cpu_features.hpp"
#include "perception/detection/class_lookup_avx512.hpp"

namespace talon::perception {
namespace {

struct Hsv {
  double h = 0, s = 0, v = 0;
};

// OpenCV's 8-bit BGR to HSV formula, in double: h in [0, 180), s and v in [0, 255].
Hsv ToHsv(double b, double g, double r) {
  const double v = std::max({b, g, r});
  const double min = std::min({b, g, r});
  const double diff = v - min;
  Hsv hsv;
  hsv.v = v;
  hsv.s = v > 0 ? 255.0 * diff / v : 0.0;
  if (diff <= 0) return hsv;
  double h_deg = 0;
  if (v == r) {
    h_deg = 60.0 * (g - b) / diff;
  } else if (v == g) {
    h_deg = 120.0 + 60.0 * (b - r) / diff;
  } else {
    h_deg = 240.0 + 60.0 * (r - g) / diff;
  }
  if (h_deg < 0) h_deg += 360.0;
  hsv.h = 0.5 * h_deg;
  return hsv;
}

bool InRange(const HsvRange& range, const Hsv& hsv) {
  return hsv.h >= range.h_min && hsv.h <= range.h_max && hsv.s >= range.s_min &&
         hsv.s <= range.s_max && hsv.v >= range.v_min && hsv.v <= range.v_max;
}

void ValidateSpec(const ColourClassSpec& spec) {
  const std::string who = "ColourSegmenter: colour '" + spec.name + "'";
  if (spec.hsv_ranges.empty()) throw std::invalid_argument(who + " has no HSV ranges");
  for (const auto& range : spec.hsv_ranges) {
    const bool ok = range.h_min >= 0 && range.h_max <= 180 && range.h_min <= range.h_max &&
                    range.s_min >= 0 && range.s_max <= 255 && range.s_min <= range.s_max &&
                    range.v_min >= 0 && range.v_max <= 255 && range.v_min <= range.v_max;
    if (!ok) {
      throw std::invalid_argument(
          who + " has an HSV range outside h in [0, 180], s and v in [0, 255], or with min > max");
    }
  }
  if (!(spec.max_blue_excess >= -255) || !(spec.min_local_contrast >= 0) ||
      !(spec.min_sky_blue_contrast >= 0)) {
    throw std::invalid_argument(who + " needs max_blue_excess >= -255 and non-negative contrasts");
  }
}

// Where the edge lies between boundary pixel p (inside) and its neighbour q = p + d
// (outside), as an offset from p's centre along d. Coverage f of a pixel is read from its
// colour as the fraction of the way from the outside colour (beyond q) to the inside colour
// (behind p); for a straight edge across the crack, offset = f_p + f_q - 0.5 whichever pixel
// the edge crosses. Without a usable colour difference (binary images, weak contrast) the
// crack's midpoint, 0.5, is the unbiased guess. This makes the outline independent of
// where the class thresholds cut an anti-aliased edge.
double SubPixelEdgeOffset(const cv::Mat& image_bgr, const cv::Mat& filled, const cv::Rect& region,
                          const cv::Point& p, int dx, int dy) {
  const cv::Point behind(p.x - dx, p.y - dy);
  const cv::Point beyond(p.x + 2 * dx, p.y + 2 * dy);
  const bool behind_inside = behind.x >= 0 && behind.y >= 0 && behind.x < region.width &&
                             behind.y < region.height && filled.at<std::uint8_t>(behind) != 0;
  if (!behind_inside) return 0.5;
  const int beyond_x = region.x + beyond.x;
  const int beyond_y = region.y + beyond.y;
  if (beyond_x < 0 || beyond_y < 0 || beyond_x >= image_bgr.cols || beyond_y >= image_bgr.rows) {
    return 0.5;
  }
  const bool beyond_in_region =
      beyond.x >= 0 && beyond.y >= 0 && beyond.x < region.width && beyond.y < region.height;
  if (beyond_in_region && filled.at<std::uint8_t>(beyond) != 0) return 0.5;
  auto colour = [&](int x, int y) {
    const cv::Vec3b c = image_bgr.at<cv::Vec3b>(y, x);
    return cv::Vec3d(c[0], c[1], c[2]);
  };
  const cv::Vec3d inside = colour(region.x + behind.x, region.y + behind.y);
  const cv::Vec3d outside = colour(beyond_x, beyond_y);
  const cv::Vec3d span = inside - outside;
  const double span2 = span.dot(span);
  constexpr double kMinContrast2 = 30.0 * 30.0;
  if (span2 < kMinContrast2) return 0.5;
  auto coverage = [&](int x, int y) {
    return std::clamp((colour(x, y) - outside).dot(span) / span2, 0.0, 1.0);
  };
  const double f_p = coverage(region.x + p.x, region.y + p.y);
  const double f_q = coverage(region.x + p.x + dx, region.y + p.y + dy);
  return std::clamp(f_p + f_q - 0.5, -0.5, 1.5);
}

}  // namespace

ColourSegmenter::ColourSegmenter(std::vector<ColourClassSpec> classes)
    : classes_(std::move(classes)), lut_((1 << 18) + 3, 0), vector_lookup_(HasAvx512Vbmi()) {
  if (classes_.empty() || static_cast<int>(classes_.size()) > kMaxClasses) {
    throw std::invalid_argument("ColourSegmenter: needs 1 to 8 colour classes, got " +
                                std::to_string(classes_.size()));
  }
  for (const auto& spec : classes_)
    ValidateSpec(spec);
  for (int index = 0; index < (1 << 18); ++index) {
    // Evaluate at the centre of the 4x4x4 colour cell.
    const double b = ((index >> 12) & 63) * 4 + 1.5;
    const double g = ((index >> 6) & 63) * 4 + 1.5;
    const double r = (index & 63) * 4 + 1.5;
    const Hsv hsv = ToHsv(b, g, r);
    std::uint8_t bits = 0;
    for (std::size_t c = 0; c < classes_.size(); ++c) {
      const auto& spec = classes_[c];
      if (b - r > spec.max_blue_excess) continue;
      const bool in_any = std::any_of(spec.hsv_ranges.begin(), spec.hsv_ranges.end(),
                                      [&](const HsvRange& range) { return InRange(range, hsv); });
      if (in_any) bits |= static_cast<std::uint8_t>(1u << c);
    }
    lut_[index] = bits;
  }
}

void ColourSegmenter::ClassifySubsampled(const cv::Mat& image_bgr, int stride,
                                         cv::Mat& bits) const {
  if (stride < 1) throw std::invalid_argument("ColourSegmenter: stride must be >= 1");
  const int rows = (image_bgr.rows + stride - 1) / stride;
  const int cols = (image_bgr.cols + stride - 1) / stride;
  bits.create(rows, cols, CV_8UC1);
  for (int row = 0; row < rows; ++row) {
    const auto* src = image_bgr.ptr<cv::Vec3b>(row * stride);
    auto* dst = bits.ptr<std::uint8_t>(row);
    // A frame reaches perception after its latency, out of the caches; its sampled rows are
    // far apart for the hardware's prefetcher, so the next one is asked for a row ahead.
    if (row + 1 < rows) {
      const auto* next = image_bgr.ptr<std::uint8_t>((row + 1) * stride);
      for (int b = 0; b < 3 * image_bgr.cols; b += 64)
        __builtin_prefetch(next + b);
    }
    const int done =
        vector_lookup_ ? LookUpClassesAvx512(lut_.data(), src[0].val, stride, cols, dst) : 0;
    for (int col = done; col < cols; ++col)
      dst[col] = ClassBits(src[col * stride]);
  }
}

void ColourSegmenter::ClassifyRegion(const cv::Mat& image_bgr, const cv::Rect& region, int class_id,
                                     cv::Mat& mask) const {
  const auto bit = static_cast<std::uint8_t>(1u << class_id);
  mask.create(region.height, region.width, CV_8UC1);
  for (int row = 0; row < region.height; ++row) {
    const auto* src = image_bgr.ptr<cv::Vec3b>(region.y + row) + region.x;
    auto* dst = mask.ptr<std::uint8_t>(row);
    for (int col = 0; col < region.width; ++col) {
      dst[col] = (ClassBits(src[col]) & bit) ? 255 : 0;
    }
  }
}

std::optional<SegmentedBlob> ColourSegmenter::SegmentLargestBlob(const cv::Mat& image_bgr,
                                                                 cv::Rect region, int class_id,
                                                                 int close_kernel_px,
                                                                 bool with_ring_colours,
                                                                 int ring_width_px) const {
  if (class_id < 0 || class_id >= class_count()) {
    throw std::invalid_argument("ColourSegmenter: class id " + std::to_string(class_id) +
                                " out of range");
  }
  region &= cv::Rect(0, 0, image_bgr.cols, image_bgr.rows);
  if (region.width < 1 || region.height < 1) return std::nullopt;
  cv::Mat mask;
  ClassifyRegion(image_bgr, region, class_id, mask);
  if (close_kernel_px > 1) {
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_RECT, {close_kernel_px, close_kernel_px}));
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return std::nullopt;
  std::size_t best = 0;
  double best_area = -1;
  for (std::size_t i = 0; i < contours.size(); ++i) {
    // Area plus half the perimeter ranks one-pixel-wide blobs above empty polygons.
    const double area = cv::contourArea(contours[i]) + 0.5 * contours[i].size();
    if (area > best_area) {
      best_area = area;
      best = i;
    }
  }
  SegmentedBlob blob;
  blob.contour_px = std::move(contours[best]);
  cv::Mat filled = cv::Mat::zeros(region.size(), CV_8UC1);
  cv::drawContours(filled, std::vector<std::vector<cv::Point>>{blob.contour_px}, 0, cv::Scalar(255),
                   cv::FILLED);
  blob.area_px2 = cv::countNonZero(filled);

  int min_x = region.width, min_y = region.height, max_x = -1, max_y = -1;
  constexpr int kDx[4] = {1, -1, 0, 0};
  constexpr int kDy[4] = {0, 0, 1, -1};
  blob.outline_px.reserve(blob.contour_px.size() * 2);
  for (const cv::Point& p : blob.contour_px) {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
    for (int k = 0; k < 4; ++k) {
      const int qx = p.x + kDx[k];
      const int qy = p.y + kDy[k];
      const bool in_region = qx >= 0 && qy >= 0 && qx < region.width && qy < region.height;
      if (in_region && filled.at<std::uint8_t>(qy, qx)) continue;
      const int image_x = region.x + qx;
      const int image_y = region.y + qy;
      if (image_x < 0 || image_y < 0 || image_x >= image_bgr.cols || image_y >= image_bgr.rows) {
        blob.touches_image_border = true;
        continue;
      }
      if (!in_region) blob.clipped_by_region = true;
      const double offset = SubPixelEdgeOffset(image_bgr, filled, region, p, kDx[k], kDy[k]);
      blob.outline_px.emplace_back(static_cast<float>(region.x + p.x + offset * kDx[k]),
                                   static_cast<float>(region.y + p.y + offset * kDy[k]));
    }
  }
  blob.box_px = cv::Rect2d(region.x + min_x - 0.5, region.y + min_y - 0.5, max_x - min_x + 1.0,
                           max_y - min_y + 1.0);

  const double polygon_area = cv::contourArea(blob.contour_px);
  const double perimeter = cv::arcLength(blob.contour_px, true);
  blob.circularity =
      perimeter > 0 ? 4.0 * std::numbers::pi * polygon_area / (perimeter * perimeter) : 0.0;
  std::vector<cv::Point> hull;
  cv::convexHull(blob.contour_px, hull);
  const double hull_area = cv::contourArea(hull);
  blob.convexity = hull_area > 0 ? polygon_area / hull_area : 0.0;

  for (cv::Point& p : blob.contour_px)
    p += region.tl();

  if (with_ring_colours) {
    const cv::Mat roi = image_bgr(region);
    blob.mean_inside_bgr = cv::mean(roi, filled);
    cv::Mat ring;
    const int k = 2 * std::max(1, ring_width_px) + 1;
    cv::dilate(filled, ring, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
    ring -= filled;
    blob.mean_ring_bgr = cv::countNonZero(ring) > 0 ? cv::mean(roi, ring) : blob.mean_inside_bgr;
  }
  return blob;
}

}  // namespace talon::perception
