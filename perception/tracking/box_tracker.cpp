#include "perception/tracking/box_tracker.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "perception/tracking/hungarian_solver.hpp"

namespace talon::perception {
namespace {

Eigen::Vector4d ToCxCyWh(const cv::Rect2d& box) {
  return {box.x + 0.5 * box.width, box.y + 0.5 * box.height, box.width, box.height};
}

cv::Rect2d ToRect(const Eigen::Vector4d& b) {
  return {b[0] - 0.5 * b[2], b[1] - 0.5 * b[3], b[2], b[3]};
}

}  // namespace

void BoxTrackerParams::Validate() const {
  kalman.Validate();
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("BoxTrackerParams: " + what);
  };
  if (!(gate_px > 0) || !std::isfinite(gate_px)) fail("gate_px must be positive");
  if (!(gate_size_factor >= 0) || !std::isfinite(gate_size_factor)) {
    fail("gate_size_factor must be non-negative");
  }
  if (!(gate_sigmas >= 0) || !std::isfinite(gate_sigmas)) fail("gate_sigmas must be >= 0");
  if (max_age < 0) fail("max_age must be >= 0, got " + std::to_string(max_age));
  if (min_hits < 1) fail("min_hits must be >= 1, got " + std::to_string(min_hits));
}

BoxTracker::BoxTracker(BoxTrackerParams params) : params_((params.Validate(), params)) {}

const std::vector<BoxTrack>& BoxTracker::Step(const std::vector<Detection>& detections,
                                              double dt_s) {
  if (!(dt_s >= 0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("BoxTracker::Step: dt_s must be finite and >= 0, got " +
                                std::to_string(dt_s));
  }
  for (BoxTrack& track : tracks_) {
    track.filter.Predict(dt_s);
    track.detection_index = -1;
  }

  const int n_tracks = static_cast<int>(tracks_.size());
  const int n_detections = static_cast<int>(detections.size());
  std::vector<int> track_of_detection(n_detections, -1);
  if (n_tracks > 0 && n_detections > 0) {
    // Gated pairs cost more than any set of admissible pairs can, so the solver uses one
    // only when nothing admissible is left; such pairs are dropped below.
    const double gated_cost = 1e6 * (1.0 + params_.gate_px);
    Eigen::MatrixXd cost(n_tracks, n_detections);
    std::vector<double> gate(n_tracks);
    for (int t = 0; t < n_tracks; ++t) {
      const Eigen::Vector4d predicted = tracks_[t].filter.box_cxcywh_px();
      // A coasting track's prediction drifts (a swaying balloon turns while unseen), so
      // the gate also opens with the predicted centre's uncertainty.
      const double centre_sigma_px = std::sqrt(tracks_[t].filter.centre_variance_px2());
      gate[t] = std::max({params_.gate_px,
                          params_.gate_size_factor * std::max(predicted[2], predicted[3]),
                          params_.gate_sigmas * centre_sigma_px});
      for (int d = 0; d < n_detections; ++d) {
        const Eigen::Vector4d measured = ToCxCyWh(detections[d].box_px);
        const double distance = (measured.head<2>() - predicted.head<2>()).norm();
        const bool admissible =
            distance <= gate[t] &&
            (!params_.match_class || detections[d].class_id == tracks_[t].class_id);
        cost(t, d) = admissible ? distance : gated_cost;
      }
    }
    const Assignment assignment = SolveAssignment(cost);
    for (int t = 0; t < n_tracks; ++t) {
      const int d = assignment.row_to_col[t];
      if (d >= 0 && cost(t, d) < gated_cost) {
        tracks_[t].detection_index = d;
        track_of_detection[d] = t;
      }
    }
  }

  for (BoxTrack& track : tracks_) {
    ++track.age_frames;
    if (track.detection_index >= 0) {
      const Detection& detection = detections[track.detection_index];
      track.filter.Update(ToCxCyWh(detection.box_px));
      track.score = detection.score;
      ++track.hits;
      ++track.consecutive_hits;
      track.consecutive_misses = 0;
      if (track.consecutive_hits >= params_.min_hits) track.confirmed = true;
    } else {
      track.consecutive_hits = 0;
      ++track.consecutive_misses;
    }
    track.box_px = ToRect(track.filter.box_cxcywh_px());
  }
  std::erase_if(tracks_,
                [&](const BoxTrack& track) { return track.consecutive_misses > params_.max_age; });

  for (int d = 0; d < n_detections; ++d) {
    if (track_of_detection[d] >= 0) continue;
    const Detection& detection = detections[d];
    BoxTrack track{.id = next_id_++,
                   .class_id = detection.class_id,
                   .filter = BoxKalmanFilter(ToCxCyWh(detection.box_px), params_.kalman),
                   .box_px = detection.box_px,
                   .age_frames = 1,
                   .hits = 1,
                   .consecutive_hits = 1,
                   .consecutive_misses = 0,
                   .confirmed = params_.min_hits <= 1,
                   .detection_index = d,
                   .score = detection.score};
    tracks_.push_back(std::move(track));
  }
  return tracks_;
}

}  // namespace talon::perception
