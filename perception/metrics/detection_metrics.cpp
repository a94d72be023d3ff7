#include "perception/metrics/detection_metrics.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "perception/detection/non_max_suppression.hpp"

namespace talon::perception {
namespace {

struct Ranked {
  int image = 0;
  int detection = 0;
  double score = 0;
};

// Marks each ranked detection of class_id true or false positive (greedy in rank order).
std::vector<char> MatchInRankOrder(const std::vector<LabelledImage>& images,
                                   const std::vector<Ranked>& ranked, int class_id,
                                   double iou_threshold) {
  std::vector<std::vector<char>> used(images.size());
  for (std::size_t i = 0; i < images.size(); ++i)
    used[i].assign(images[i].truth.size(), 0);
  std::vector<char> is_tp(ranked.size(), 0);
  for (std::size_t r = 0; r < ranked.size(); ++r) {
    const LabelledImage& image = images[ranked[r].image];
    const cv::Rect2d& box = image.detections[ranked[r].detection].box_px;
    int best = -1;
    double best_iou = iou_threshold;
    for (std::size_t t = 0; t < image.truth.size(); ++t) {
      if (used[ranked[r].image][t] || image.truth[t].class_id != class_id) continue;
      const double iou = BoxIoU(box, image.truth[t].box_px);
      if (iou >= best_iou) {
        best_iou = iou;
        best = static_cast<int>(t);
      }
    }
    if (best >= 0) {
      used[ranked[r].image][best] = 1;
      is_tp[r] = 1;
    }
  }
  return is_tp;
}

}  // namespace

DetectionMetrics EvaluateDetections(const std::vector<LabelledImage>& images, double iou_threshold,
                                    double score_threshold) {
  if (!(iou_threshold > 0 && iou_threshold <= 1)) {
    throw std::invalid_argument("EvaluateDetections: iou_threshold must be in (0, 1], got " +
                                std::to_string(iou_threshold));
  }
  int class_count = 0;
  for (const auto& image : images) {
    for (const auto& truth : image.truth)
      class_count = std::max(class_count, truth.class_id + 1);
    for (const auto& d : image.detections)
      class_count = std::max(class_count, d.class_id + 1);
  }
  DetectionMetrics metrics;
  metrics.average_precision.assign(class_count, -1.0);
  int classes_with_truth = 0;
  double ap_sum = 0;
  for (int c = 0; c < class_count; ++c) {
    int truth_count = 0;
    std::vector<Ranked> ranked;
    for (std::size_t i = 0; i < images.size(); ++i) {
      for (const auto& truth : images[i].truth)
        truth_count += truth.class_id == c;
      for (std::size_t d = 0; d < images[i].detections.size(); ++d) {
        if (images[i].detections[d].class_id == c) {
          ranked.push_back(
              {static_cast<int>(i), static_cast<int>(d), images[i].detections[d].score});
        }
      }
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const Ranked& a, const Ranked& b) { return a.score > b.score; });
    // Precision and recall at the threshold: the ranked prefix above it.
    std::vector<Ranked> above;
    for (const auto& r : ranked) {
      if (r.score >= score_threshold) above.push_back(r);
    }
    const std::vector<char> tp_above = MatchInRankOrder(images, above, c, iou_threshold);
    const int tp = static_cast<int>(std::count(tp_above.begin(), tp_above.end(), 1));
    metrics.true_positives += tp;
    metrics.false_positives += static_cast<int>(above.size()) - tp;
    metrics.false_negatives += truth_count - tp;
    if (truth_count == 0) continue;
    // AP: area under the precision envelope over all ranks.
    const std::vector<char> is_tp = MatchInRankOrder(images, ranked, c, iou_threshold);
    std::vector<double> precision(ranked.size()), recall(ranked.size());
    int cumulative_tp = 0;
    for (std::size_t r = 0; r < ranked.size(); ++r) {
      cumulative_tp += is_tp[r];
      precision[r] = static_cast<double>(cumulative_tp) / (r + 1);
      recall[r] = static_cast<double>(cumulative_tp) / truth_count;
    }
    for (int r = static_cast<int>(ranked.size()) - 2; r >= 0; --r) {
      precision[r] = std::max(precision[r], precision[r + 1]);
    }
    double ap = 0;
    double previous_recall = 0;
    for (std::size_t r = 0; r < ranked.size(); ++r) {
      ap += (recall[r] - previous_recall) * precision[r];
      previous_recall = recall[r];
    }
    metrics.average_precision[c] = ap;
    ap_sum += ap;
    ++classes_with_truth;
  }
  const int found = metrics.true_positives + metrics.false_positives;
  const int present = metrics.true_positives + metrics.false_negatives;
  metrics.precision = found > 0 ? static_cast<double>(metrics.true_positives) / found : 0.0;
  metrics.recall = present > 0 ? static_cast<double>(metrics.true_positives) / present : 0.0;
  metrics.mean_average_precision = classes_with_truth > 0 ? ap_sum / classes_with_truth : 0.0;
  return metrics;
}

}  // namespace talon::perception
