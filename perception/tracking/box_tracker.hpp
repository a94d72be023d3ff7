#pragma once

#include <cstdint>
#include <vector>

#include "perception/detection/detection.hpp"
#include "perception/tracking/box_kalman_filter.hpp"
#include "perception/tracking/box_track.hpp"

namespace talon::perception {

/// Parameters of BoxTracker.
struct BoxTrackerParams {
  BoxKalmanParams kalman;
  /// A detection may match a track only when their centres are closer than
  /// max(gate_px, gate_size_factor * the track's larger box side,
  ///     gate_sigmas * the predicted centre's standard deviation).
  double gate_px = 30.0;
  double gate_size_factor = 1.0;
  double gate_sigmas = 3.0;
  /// A track survives up to max_age consecutive missed steps and is deleted on the next.
  int max_age = 5;
  /// Consecutive matches before a track is confirmed.
  int min_hits = 3;
  /// Detections of another class never match a track.
  bool match_class = true;

  /// Throws std::invalid_argument naming the first bad field.
  void Validate() const;
};

/// The reference design's multi-balloon tracker: a constant-velocity Kalman filter per
/// balloon on [cx, cy, w, h]; each step predicts every track, associates detections to
/// tracks by the Hungarian algorithm on the distance between detection centres and
/// predicted centres (gated pairs get a large finite cost and are dropped after solving),
/// corrects matched tracks, coasts unmatched ones, deletes those missed more than max_age
/// times in a row, and starts a track with a fresh id for each unmatched detection.
class BoxTracker {
 public:
  /// Throws std::invalid_argument on bad parameters.
  explicit BoxTracker(BoxTrackerParams params);

  /// One frame, dt_s after the previous one. Returns the live tracks (oldest first).
  /// Throws std::invalid_argument unless dt_s >= 0.
  const std::vector<BoxTrack>& Step(const std::vector<Detection>& detections, double dt_s);

  const std::vector<BoxTrack>& tracks() const { return tracks_; }
  const BoxTrackerParams& params() const { return params_; }

 private:
  BoxTrackerParams params_;
  std::vector<BoxTrack> tracks_;
  std::int64_t next_id_ = 1;
};

}  // namespace talon::perception
