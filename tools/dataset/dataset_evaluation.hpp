#pragma once

#include <map>
#include <string>

#include "perception/detection/detector.hpp"
#include "perception/metrics/detection_metrics.hpp"

namespace talon::tools {

/// A detector's figures on a `talon dataset` folder.
struct DatasetEvaluation {
  int images = 0;
  int truth_boxes = 0;
  /// Class-agnostic (every detection is a balloon, whatever its class id): precision and
  /// recall at score_threshold, AP over all scores (mAP@iou_threshold with one class).
  perception::DetectionMetrics metrics;
  /// Recall at score_threshold per balloon colour (from annotations.json), and how many.
  std::map<std::string, double> recall_by_colour;
  std::map<std::string, int> truth_by_colour;
  double detect_ms_per_frame = 0;  ///< mean wall time of Detect
};

/// Runs `detector` on every image of the data set in `dir` (images/, labels/ and
/// annotations.json as WriteDataset makes them) and scores it against the labels with
/// perception::EvaluateDetections. For a full precision-recall curve the detector should
/// report low-scoring boxes too; score_threshold is where precision and recall are read.
/// Throws std::invalid_argument when the folder is not a data set or an image is unreadable.
DatasetEvaluation EvaluateOnDataset(perception::Detector& detector, const std::string& dir,
                                    double iou_threshold, double score_threshold);

}  // namespace talon::tools
