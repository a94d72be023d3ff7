#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "perception/camera/pinhole_camera.hpp"
#include "sim/camera_spec.hpp"
#include "sim/scene_view.hpp"

namespace talon::sim {

/// Draws what a camera sees on the CPU with OpenCV, painter's order, far to near:
///   sky (a gradient band above the horizon), the ground plane clipped to the view frustum
///   (so its edge is the true horizon at any attitude), a seeded pattern of ground patches
///   and a grid of tracks, the take-off zone, the nets' posts and top ropes, then poles,
///   shaded balloons, distractors and other UAVs sorted by depth; then optional noise and
///   motion blur. Every projection goes through perception's PinholeCamera, so the pixels
///   agree with the model perception inverts. Spheres are drawn as circles of the exact
///   angular radius asin(r / d); the small elongation of an off-axis sphere is not drawn.
class CameraRenderer {
 public:
  /// texture_seed fixes the ground pattern (the same for every camera of a run); noise
  /// draws the pixel noise.
  CameraRenderer(const CameraSpec& spec, const ArenaSpec& arena, std::uint64_t texture_seed,
                 std::mt19937_64 noise);

  /// Renders the scene from the camera pose X_WC into image (allocated on first use).
  /// skip_uav_index is the UAV carrying the camera (not drawn); w_C is the camera's angular
  /// velocity in its own frame, used for motion blur.
  void Render(const Eigen::Isometry3d& X_WC, const SceneView& scene, int skip_uav_index,
              const Eigen::Vector3d& w_C, cv::Mat& image);

  const perception::PinholeCamera& camera() const { return camera_; }
  const CameraSpec& spec() const { return spec_; }

 private:
  struct GroundPatch {
    std::vector<Eigen::Vector3d> corners_W;
    cv::Scalar colour;
  };
  void DrawSkyAndGround(const Eigen::Isometry3d& X_CW, cv::Mat& image) const;
  void DrawGroundDetail(const Eigen::Isometry3d& X_CW, cv::Mat& image) const;
  void DrawNets(const Eigen::Isometry3d& X_CW, cv::Mat& image) const;
  void DrawObjects(const Eigen::Isometry3d& X_CW, const SceneView& scene, int skip_uav_index,
                   cv::Mat& image) const;
  void DrawSphere(const Eigen::Vector3d& p_C, double radius_m, const cv::Scalar& colour,
                  const Eigen::Vector3d& to_sun_C, cv::Mat& image) const;
  /// Fills the convex hull of a box D of the given size, centred on D's origin.
  void DrawBox(const Eigen::Isometry3d& X_CD, const Eigen::Vector3d& size_m,
               const cv::Scalar& colour, cv::Mat& image) const;
  void ApplyNoiseAndBlur(const Eigen::Vector3d& w_C, cv::Mat& image);
  /// Clips a convex polygon (world points) to the view frustum and fills its image.
  void FillPolygon_W(const Eigen::Isometry3d& X_CW, const std::vector<Eigen::Vector3d>& p_W,
                     const cv::Scalar& colour, cv::Mat& image) const;
  void DrawSegment_W(const Eigen::Isometry3d& X_CW, const Eigen::Vector3d& a_W,
                     const Eigen::Vector3d& b_W, double width_m, const cv::Scalar& colour,
                     cv::Mat& image) const;

  CameraSpec spec_;
  ArenaSpec arena_;
  perception::PinholeCamera camera_;
  std::mt19937_64 noise_;
  /// Inward normals of the four side planes of the view frustum, in C.
  std::vector<Eigen::Vector3d> frustum_normals_C_;
  std::vector<GroundPatch> patches_;
  cv::Mat noise_image_;
};

}  // namespace talon::sim
