#include "perception/pipeline/detect_and_localise.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace talon::perception {

std::vector<LocalisedDetection> DetectAndLocalise(const cv::Mat& image_bgr, Detector& detector,
                                                  const BalloonLocaliser& localiser,
                                                  const ColourSegmenter& segmenter,
                                                  const DetectorContext& context,
                                                  BoxLocalisation boxes) {
  std::vector<LocalisedDetection> results;
  for (Detection& detection : detector.Detect(image_bgr, context)) {
    LocalisedDetection result;
    if (!detection.outline_px.empty()) {
      result.estimate = localiser.LocaliseOutline(detection.outline_px);
      if (result.estimate) result.estimate->box_px = detection.box_px;
    } else if (boxes == BoxLocalisation::kBoxSize) {
      result.estimate = localiser.LocaliseBox(detection.box_px);
    } else if (detection.class_id >= 0 && detection.class_id < segmenter.class_count()) {
      result.estimate =
          localiser.LocaliseInBox(image_bgr, detection.box_px, detection.class_id, segmenter);
    }
    if (result.estimate) result.estimate->class_id = detection.class_id;
    result.detection = std::move(detection);
    results.push_back(std::move(result));
  }
  // Sort keys, not the elements: nearest first, unlocalised last. (Sorting the optionals
  // themselves trips GCC 12's -Wmaybe-uninitialized false positive.)
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const double depth_m = results[i].estimate ? results[i].estimate->p_CT.z()
                                               : std::numeric_limits<double>::infinity();
    order.emplace_back(depth_m, i);
  }
  std::stable_sort(order.begin(), order.end());
  std::vector<LocalisedDetection> sorted;
  sorted.reserve(results.size());
  for (const auto& [depth_m, i] : order)
    sorted.push_back(std::move(results[i]));
  return sorted;
}

}  // namespace talon::perception
