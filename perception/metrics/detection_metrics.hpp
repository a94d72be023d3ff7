#pragma once

#include <vector>

#include "perception/detection/detection.hpp"
#include "perception/metrics/labelled_box.hpp"

namespace talon::perception {

/// One labelled image: its ground-truth boxes and a detector's output.
struct LabelledImage {
  std::vector<LabelledBox> truth;
  std::vector<Detection> detections;
};

/// Precision and recall at a score threshold, and average precision per class.
struct DetectionMetrics {
  int true_positives = 0;  ///< at score_threshold
  int false_positives = 0;
  int false_negatives = 0;
  double precision = 0;
  double recall = 0;
  /// AP at the IoU threshold per class id (index), all-point interpolation (the area under
  /// the precision envelope); -1 for a class without ground truth.
  std::vector<double> average_precision;
  double mean_average_precision = 0;  ///< mean AP over classes with ground truth (mAP@0.5)
};

/// Detections match ground truth greedily in descending score order, each to the unmatched
/// truth box of its class in the same image with the highest IoU, if that reaches
/// iou_threshold (0.5 gives mAP@0.5). Throws std::invalid_argument unless iou_threshold is
/// in (0, 1].
DetectionMetrics EvaluateDetections(const std::vector<LabelledImage>& images,
                                    double iou_threshold = 0.5, double score_threshold = 0.5);

}  // namespace talon::perception
