#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "perception/detection/colour_class_spec.hpp"

namespace talon::perception {

/// One connected blob of a colour class, cut out of an image region.
struct SegmentedBlob {
  /// Boundary pixel centres, image coordinates, in contour order.
  std::vector<cv::Point> contour_px;
  /// Sub-pixel silhouette points: the midpoints between each boundary pixel and its
  /// outside 4-neighbours. Unlike pixel centres they are unbiased for the true edge, which
  /// the range from a known diameter needs (half a pixel on a 7 px radius is 7 % of range).
  /// Points against the image border are left out: the true edge is not seen there.
  std::vector<cv::Point2f> outline_px;
  /// Pixel-edge box (see Detection::box_px).
  cv::Rect2d box_px;
  double area_px2 = 0;     ///< filled pixel count (holes filled)
  double circularity = 0;  ///< 4 pi A / P^2 of the contour polygon
  double convexity = 0;    ///< contour area / convex hull area
  bool touches_image_border = false;
  /// The blob reaches the edge of the region it was cut from (region too small).
  bool clipped_by_region = false;
  /// Mean BGR inside the filled blob and in a ring just outside it (only filled in when
  /// asked for; the ring lies within the region).
  cv::Scalar mean_inside_bgr;
  cv::Scalar mean_ring_bgr;
};

/// Classifies BGR pixels into up to eight colour classes with one lookup each: the class
/// predicates (HSV ranges, blue excess) are evaluated once per 6-bit-per-channel colour
/// cell when the segmenter is built, so segmenting costs a table read per pixel instead
/// of an HSV conversion and range tests.
class ColourSegmenter {
 public:
  static constexpr int kMaxClasses = 8;

  /// Throws std::invalid_argument on no classes, more than kMaxClasses, a class without
  /// HSV ranges, or ranges outside OpenCV's 8-bit HSV bounds.
  explicit ColourSegmenter(std::vector<ColourClassSpec> classes);

  int class_count() const { return static_cast<int>(classes_.size()); }
  const ColourClassSpec& spec(int class_id) const { return classes_.at(class_id); }

  /// Bit c set when the colour belongs to class c.
  std::uint8_t ClassBits(const cv::Vec3b& bgr) const {
    return lut_[(static_cast<int>(bgr[0] >> 2) << 12) | (static_cast<int>(bgr[1] >> 2) << 6) |
                (bgr[2] >> 2)];
  }

  /// Class bits of every stride-th pixel (rows and columns), into a CV_8UC1 image of
  /// ceil(rows / stride) x ceil(cols / stride). With AVX-512 VBMI, strides 1 and 2 look up
  /// sixteen pixels at a time (class_lookup_avx512.hpp), the same bits.
  void ClassifySubsampled(const cv::Mat& image_bgr, int stride, cv::Mat& bits) const;

  /// From now on, one pixel at a time, as on a machine without AVX-512 (a test compares the
  /// two).
  void UseScalarPath() { vector_lookup_ = false; }

  /// 255 where the pixel in `region` belongs to class_id, else 0 (CV_8UC1, region's size).
  void ClassifyRegion(const cv::Mat& image_bgr, const cv::Rect& region, int class_id,
                      cv::Mat& mask) const;

  /// The largest blob of class_id inside region (clipped to the image), holes filled, after
  /// a closing with a close_kernel_px square (0 or 1: none). nullopt when there is none.
  /// with_ring_colours fills the mean colours (a ring of ring_width_px).
  std::optional<SegmentedBlob> SegmentLargestBlob(const cv::Mat& image_bgr, cv::Rect region,
                                                  int class_id, int close_kernel_px = 0,
                                                  bool with_ring_colours = false,
                                                  int ring_width_px = 3) const;

 private:
  std::vector<ColourClassSpec> classes_;
  /// 2^18 classes and three bytes of padding, for the vector path's four-byte reads.
  std::vector<std::uint8_t> lut_;
  bool vector_lookup_ = false;
};

}  // namespace talon::perception
