#pragma once

#include <Eigen/Core>

namespace talon::sim {

/// The range to one balloon the depth sensor sees, tagged with the pixel of the balloon's
/// centre in the sensor's camera so perception can pair it with a detection.
struct DepthReading {
  double time_s = 0.0;
  int uav_index = 0;
  /// Pixel of the balloon's centre in the depth sensor's camera.
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  /// Distance from the camera to the nearest point of the balloon's surface, with noise.
  double range_m = 0.0;
  /// The balloon really measured, for scoring and traces only: a Platform must not hand it
  /// to the mission.
  int truth_balloon_id = -1;
};

}  // namespace talon::sim
