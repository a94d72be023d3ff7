#pragma once

#include <opencv2/core/types.hpp>
#include <vector>

namespace talon::perception {

/// One balloon candidate found in one image.
struct Detection {
  /// Axis-aligned box in pixel-edge coordinates: a box around pixel centres u0..u1 spans
  /// [u0 - 0.5, u1 + 0.5] (see CameraIntrinsics for the pixel convention).
  cv::Rect2d box_px;
  /// Confidence in [0, 1]; detectors differ in what it means, higher is better.
  double score = 0.0;
  /// Index into the detector's class list (colour class, or DNN class).
  int class_id = 0;
  /// Sub-pixel outline points on the silhouette boundary (distorted pixels), excluding
  /// points on the image border. Empty when the detector gives boxes only (DNN).
  std::vector<cv::Point2f> outline_px;
};

}  // namespace talon::perception
