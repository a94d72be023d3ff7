#pragma once

#include <vector>

#include "perception/detection/detection.hpp"

namespace talon::perception {

/// Intersection over union of two boxes; 0 when both are empty.
double BoxIoU(const cv::Rect2d& a, const cv::Rect2d& b);

/// Greedy non-maximum suppression per class: detections in descending score order are
/// kept unless they overlap an already kept detection of the same class by an IoU
/// strictly above iou_threshold. Returns the kept detections, best first. Throws
/// std::invalid_argument unless iou_threshold is in [0, 1].
std::vector<Detection> NonMaxSuppression(std::vector<Detection> detections, double iou_threshold);

}  // namespace talon::perception
