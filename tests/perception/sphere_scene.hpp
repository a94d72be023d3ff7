#pragma once

// Test-only scene renderer: draws balloons by exact ray-sphere intersection through the
// camera model (so off-axis balloons image as the true ellipses, with distortion), over a
// sky, ground or horizon background, with optional supersampling for anti-aliased edges.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "perception/camera/pinhole_camera.hpp"

namespace talon::perception::testing {

struct SceneBalloon {
  Eigen::Vector3d p_CT = Eigen::Vector3d(0, 0, 10);
  double radius_m = 0.225;
  cv::Vec3d colour_bgr = {40, 40, 210};
};

enum class Background { kSky, kGround, kHorizon };

struct SceneOptions {
  Background background = Background::kSky;
  double horizon_row_px = 240;  ///< for kHorizon
  int supersample = 3;          ///< rays per pixel side
  double noise_std = 2.0;       ///< per-channel pixel noise
  std::uint64_t seed = 1;
};

inline const cv::Vec3d kRedBgr(40, 35, 205);
inline const cv::Vec3d kGreenBgr(45, 170, 40);
inline const cv::Vec3d kWhiteBgr(246, 246, 244);

/// Renders the scene; balloons are shaded (ambient plus Lambert from above), nearest wins.
cv::Mat RenderScene(const PinholeCamera& camera, const std::vector<SceneBalloon>& balloons,
                    const SceneOptions& options);

/// The exact pixel-edge bounding box of a sphere's silhouette (dense tangent-circle samples).
cv::Rect2d TrueSphereBox(const PinholeCamera& camera, const Eigen::Vector3d& p_CT, double radius_m);

/// A depth camera like a decimated RealSense D435: 212 x 120 px, 87 x 58 degrees, no distortion.
CameraIntrinsics D435Depth();

/// A depth image (CV_32FC1, z along the axis) of the ideal pinhole k seeing one sphere at
/// p_DT (in the depth camera's frame) before a background at background_m. Pixels whose
/// centre ray passes farther than rim_fraction * radius from the sphere's centre read the
/// background instead, as the pole or the background may win at a real balloon's rim.
cv::Mat SphereDepthImage(const CameraIntrinsics& k, const Eigen::Vector3d& p_DT, double radius_m,
                         double background_m, double rim_fraction = 1.0);

/// A point at `range_m` whose ray makes `off_axis_rad` with the optical axis, in the image
/// direction `direction_rad` (0: right, pi/2: down).
Eigen::Vector3d PointOffAxis(double range_m, double off_axis_rad, double direction_rad);

}  // namespace talon::perception::testing
