#include "perception/detection/non_max_suppression.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace talon::perception {

double BoxIoU(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  const double uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0;
}

std::vector<Detection> NonMaxSuppression(std::vector<Detection> detections, double iou_threshold) {
  if (!(iou_threshold >= 0 && iou_threshold <= 1)) {
    throw std::invalid_argument("NonMaxSuppression: iou_threshold must be in [0, 1], got " +
                                std::to_string(iou_threshold));
  }
  std::stable_sort(detections.begin(), detections.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  std::vector<Detection> kept;
  for (auto& candidate : detections) {
    const bool suppressed = std::any_of(kept.begin(), kept.end(), [&](const Detection& k) {
      return k.class_id == candidate.class_id && BoxIoU(k.box_px, candidate.box_px) > iou_threshold;
    });
    if (!suppressed) kept.push_back(std::move(candidate));
  }
  return kept;
}

}  // namespace talon::perception
