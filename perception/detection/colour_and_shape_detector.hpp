#pragma once

#include <array>
#include <string>
#include <vector>

#include "perception/detection/colour_class_spec.hpp"
#include "perception/detection/colour_segmenter.hpp"
#include "perception/detection/detector.hpp"

namespace talon::perception {

/// Parameters of ColourAndShapeDetector. class_id of a detection indexes `colours`.
struct ColourAndShapeDetectorParams {
  std::vector<ColourClassSpec> colours;
  /// The first pass classifies every coarse_stride-th pixel only; blobs it finds are then
  /// segmented at full resolution. 0 picks round(width / 320): 2 at 640x480, 4 at
  /// 1280x720, the same angular sampling for the same field of view.
  int coarse_stride = 0;
  /// Gates applied to the coarse blob, before any fitting.
  double min_diameter_px = 3.0;
  double max_diameter_px = 600.0;
  /// Shape checks on the full-resolution contour.
  double min_circularity = 0.6;
  double min_convexity = 0.85;
  /// minor / major axis of the fitted ellipse. A balloon stays above 0.85 even blurred or at
  /// a distorting lens's edge; a board or a bin in the balloons' colour seldom reaches 0.75.
  double min_axis_ratio = 0.68;
  /// Closing kernel on the full-resolution mask (bridges anti-aliased gaps); 0 for none.
  int close_kernel_px = 3;
  /// Margin added around a coarse blob for the full-resolution pass.
  int region_margin_px = 4;

  /// One preset (ColourClassSpec::Preset) per name, in order.
  static ColourAndShapeDetectorParams ForColours(const std::vector<std::string>& names);

  /// Reads parameters from an OpenCV FileStorage file (YAML or JSON), for example
  ///   {"coarse_stride": 2, "colours": [{"name": "red", "hsv_ranges": [[0,10,110,255,60,255]],
  ///     "max_blue_excess": 255}]}
  /// Missing keys keep their defaults. Throws std::invalid_argument naming the file and key.
  static ColourAndShapeDetectorParams FromFile(const std::string& path);

  /// Throws std::invalid_argument naming the first bad field.
  void Validate() const;
};

/// Finds balloons by colour and shape: a lookup-table colour classification on a
/// subsampled image, connected components gated by size, then per candidate a
/// full-resolution segmentation, roundness, convexity and ellipse-axis checks, and for
/// white balloons local contrast and a blue-versus-white sky check with the horizon prior.
/// Detections carry the sub-pixel outline that localisation fits.
class ColourAndShapeDetector final : public Detector {
 public:
  /// Throws std::invalid_argument on bad parameters.
  explicit ColourAndShapeDetector(ColourAndShapeDetectorParams params);

  using Detector::Detect;
  std::vector<Detection> Detect(const cv::Mat& image_bgr, const DetectorContext& context) override;

  const ColourAndShapeDetectorParams& params() const { return params_; }
  const ColourSegmenter& segmenter() const { return segmenter_; }

 private:
  // A connected region of the subsampled class image (8-connected), in coarse pixels.
  struct CoarseBlob {
    cv::Rect box;
    int area = 0;
    std::array<int, ColourSegmenter::kMaxClasses> votes{};  // pixels per class bit
  };

  // Finds the 8-connected regions of non-zero pixels of a CV_8UC1 class-bit image,
  // clearing the image as it goes.
  static void FindCoarseBlobs(cv::Mat& bits, int class_count, std::vector<CoarseBlob>& blobs,
                              std::vector<cv::Point>& stack);

  bool PassesContrastChecks(const SegmentedBlob& blob, const ColourClassSpec& spec,
                            const DetectorContext& context) const;

  ColourAndShapeDetectorParams params_;
  ColourSegmenter segmenter_;
  cv::Mat coarse_bits_;
  std::vector<CoarseBlob> coarse_blobs_;
  std::vector<cv::Point> flood_stack_;
};

}  // namespace talon::perception
