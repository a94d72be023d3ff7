#pragma once

#include <cstdint>
#include <opencv2/core/types.hpp>

#include "perception/tracking/box_kalman_filter.hpp"

namespace talon::perception {

/// One tracked balloon in the image.
struct BoxTrack {
  std::int64_t id = 0;  ///< unique within a tracker, never reused
  int class_id = 0;
  BoxKalmanFilter filter;
  cv::Rect2d box_px;   ///< the filter's box after this step (pixel-edge coordinates)
  int age_frames = 0;  ///< steps since the track was born
  int hits = 0;        ///< matched steps in total
  int consecutive_hits = 0;
  int consecutive_misses = 0;
  /// True once the track has had min_hits consecutive matches; stays true until deletion,
  /// so a missed frame does not make the UAV turn away.
  bool confirmed = false;
  /// Index into this step's detections of the one matched to the track, -1 if coasting.
  int detection_index = -1;
  double score = 0;  ///< the last matched detection's score
};

}  // namespace talon::perception
