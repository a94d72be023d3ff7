#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core/types.hpp>

namespace talon::perception {

/// Where one balloon in view is, from one frame.
struct BalloonEstimate {
  std::int64_t track_id = -1;  ///< the tracker's id, -1 when localised without a track
  int class_id = 0;
  bool confirmed = false;  ///< the track has had min_hits consecutive matches
  cv::Rect2d box_px;
  Eigen::Vector3d p_CT = Eigen::Vector3d::Zero();   ///< balloon centre from the camera, in C
  Eigen::Vector3d p_WT = Eigen::Vector3d::Zero();   ///< balloon centre in W (after ToWorld)
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();   ///< the camera's centre in W (after ToWorld)
  Eigen::Vector3d o_CT = Eigen::Vector3d::UnitZ();  ///< unit ray to the centre, in C
  double range_m = 0;                               ///< |p_CT|
  double range_sigma_m = 0;                         ///< one standard deviation along the ray
  double bearing_sigma_rad = 0;
  double vision_range_m = 0;  ///< range from the known diameter alone
  bool depth_fused = false;
  /// The depth camera saw where its size puts it and found it further off
  /// (BalloonLocaliser::RefutedByDepth): something larger than a balloon, not one. Its range
  /// stays the size-based one; no depth is fused.
  bool depth_refuted = false;
  /// When depth_refuted: the range along the centre ray to the surface the depth camera saw
  /// there (+infinity: nothing within its span), where the thing really is.
  double depth_refuting_range_m = 0.0;
  int outline_points = 0;
};

}  // namespace talon::perception
