#include "perception/metrics/mot_metrics.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include "perception/detection/non_max_suppression.hpp"
#include "perception/tracking/hungarian_solver.hpp"

namespace talon::perception {

MotMetrics EvaluateMot(const std::vector<MotFrame>& frames, double iou_threshold) {
  if (!(iou_threshold > 0 && iou_threshold <= 1)) {
    throw std::invalid_argument("EvaluateMot: iou_threshold must be in (0, 1], got " +
                                std::to_string(iou_threshold));
  }
  MotMetrics metrics;
  std::map<std::int64_t, std::int64_t> last_hypothesis_of;              // truth id -> hypothesis id
  std::map<std::pair<std::int64_t, std::int64_t>, int> frames_matched;  // for IDF1
  double iou_sum = 0;
  constexpr double kGated = 1e6;

  for (const MotFrame& frame : frames) {
    ++metrics.frames;
    const int n_truth = static_cast<int>(frame.truth.size());
    const int n_hyp = static_cast<int>(frame.hypotheses.size());
    metrics.truth_count += n_truth;
    metrics.hypothesis_count += n_hyp;
    Eigen::MatrixXd iou(n_truth, n_hyp);
    for (int t = 0; t < n_truth; ++t) {
      for (int h = 0; h < n_hyp; ++h) {
        iou(t, h) = BoxIoU(frame.truth[t].box_px, frame.hypotheses[h].box_px);
        if (iou(t, h) >= iou_threshold) {
          ++frames_matched[{frame.truth[t].id, frame.hypotheses[h].id}];
        }
      }
    }
    std::vector<int> hyp_of_truth(n_truth, -1);
    std::vector<char> hyp_used(n_hyp, 0);
    // Keep last frame's correspondences that still hold.
    for (int t = 0; t < n_truth; ++t) {
      const auto last = last_hypothesis_of.find(frame.truth[t].id);
      if (last == last_hypothesis_of.end()) continue;
      for (int h = 0; h < n_hyp; ++h) {
        if (!hyp_used[h] && frame.hypotheses[h].id == last->second && iou(t, h) >= iou_threshold) {
          hyp_of_truth[t] = h;
          hyp_used[h] = 1;
          break;
        }
      }
    }
    // Match the rest on 1 - IoU.
    std::vector<int> free_truth, free_hyp;
    for (int t = 0; t < n_truth; ++t) {
      if (hyp_of_truth[t] < 0) free_truth.push_back(t);
    }
    for (int h = 0; h < n_hyp; ++h) {
      if (!hyp_used[h]) free_hyp.push_back(h);
    }
    if (!free_truth.empty() && !free_hyp.empty()) {
      Eigen::MatrixXd cost(free_truth.size(), free_hyp.size());
      for (std::size_t i = 0; i < free_truth.size(); ++i) {
        for (std::size_t j = 0; j < free_hyp.size(); ++j) {
          const double value = iou(free_truth[i], free_hyp[j]);
          cost(i, j) = value >= iou_threshold ? 1.0 - value : kGated;
        }
      }
      const Assignment assignment = SolveAssignment(cost);
      for (std::size_t i = 0; i < free_truth.size(); ++i) {
        const int j = assignment.row_to_col[i];
        if (j < 0 || cost(i, j) >= kGated) continue;
        const int t = free_truth[i];
        const int h = free_hyp[j];
        hyp_of_truth[t] = h;
        hyp_used[h] = 1;
        const auto last = last_hypothesis_of.find(frame.truth[t].id);
        if (last != last_hypothesis_of.end() && last->second != frame.hypotheses[h].id) {
          ++metrics.id_switches;
        }
      }
    }
    for (int t = 0; t < n_truth; ++t) {
      const int h = hyp_of_truth[t];
      if (h < 0) {
        ++metrics.misses;
        continue;
      }
      ++metrics.matches;
      iou_sum += iou(t, h);
      last_hypothesis_of[frame.truth[t].id] = frame.hypotheses[h].id;
    }
    metrics.false_positives +=
        n_hyp - static_cast<int>(std::count(hyp_used.begin(), hyp_used.end(), 1));
  }

  metrics.mota = metrics.truth_count > 0
                     ? 1.0 - static_cast<double>(metrics.misses + metrics.false_positives +
                                                 metrics.id_switches) /
                                 metrics.truth_count
                     : 0.0;
  metrics.motp = metrics.matches > 0 ? iou_sum / metrics.matches : 0.0;

  // IDF1: the best one-to-one map between truth ids and hypothesis ids.
  std::map<std::int64_t, int> truth_index, hyp_index;
  for (const auto& [pair, count] : frames_matched) {
    truth_index.emplace(pair.first, static_cast<int>(truth_index.size()));
    hyp_index.emplace(pair.second, static_cast<int>(hyp_index.size()));
  }
  if (!truth_index.empty()) {
    Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(truth_index.size(), hyp_index.size());
    for (const auto& [pair, count] : frames_matched) {
      cost(truth_index[pair.first], hyp_index[pair.second]) = -count;
    }
    const Assignment assignment = SolveAssignment(cost);
    metrics.idtp = static_cast<int>(-assignment.total_cost + 0.5);
  }
  metrics.idfn = metrics.truth_count - metrics.idtp;
  metrics.idfp = metrics.hypothesis_count - metrics.idtp;
  const int denominator = metrics.truth_count + metrics.hypothesis_count;
  metrics.idf1 = denominator > 0 ? 2.0 * metrics.idtp / denominator : 0.0;
  return metrics;
}

}  // namespace talon::perception
