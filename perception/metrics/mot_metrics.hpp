#pragma once

#include <vector>

#include "perception/metrics/labelled_box.hpp"

namespace talon::perception {

/// One frame of a tracking evaluation.
struct MotFrame {
  std::vector<LabelledBox> truth;
  std::vector<LabelledBox> hypotheses;
};

/// CLEAR MOT and identity metrics over a sequence.
struct MotMetrics {
  int frames = 0;
  int truth_count = 0;  ///< ground-truth boxes over all frames
  int hypothesis_count = 0;
  int matches = 0;
  int misses = 0;  ///< false negatives
  int false_positives = 0;
  int id_switches = 0;
  double mota = 0;  ///< 1 - (misses + false positives + id switches) / truth_count
  double motp = 0;  ///< mean IoU of matched pairs (higher is better)
  int idtp = 0, idfp = 0, idfn = 0;
  double idf1 = 0;  ///< 2 IDTP / (truth_count + hypothesis_count)
};

/// Evaluates hypotheses against ground truth. A pair may match when its IoU reaches
/// iou_threshold. Per frame (CLEAR MOT): a ground-truth object keeps last frame's hypothesis
/// if that pair may still match; the rest are matched by the Hungarian algorithm on
/// 1 - IoU; an object matched to another hypothesis than the one it last had is an id
/// switch. IDF1 uses the one-to-one map between object and hypothesis ids that maximises
/// the frames they match (Hungarian again). Throws std::invalid_argument unless
/// iou_threshold is in (0, 1].
MotMetrics EvaluateMot(const std::vector<MotFrame>& frames, double iou_threshold = 0.5);

}  // namespace talon::perception
