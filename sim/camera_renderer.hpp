#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <random>
#include <unordered_map>
#include <vector>

#include "perception/camera/pinhole_camera.hpp"
#include "sim/auto_exposure.hpp"
#include "sim/camera_spec.hpp"
#include "sim/lens_distortion.hpp"
#include "sim/scene_view.hpp"
#include "sim/sensor_noise.hpp"

namespace talon::sim {

/// Draws what a camera sees on the CPU with OpenCV, as a real camera records it.
/// The scene, through an ideal pinhole, painter's order, far to near: a sky graded from the
/// horizon to the zenith, the ground plane clipped to the view frustum (so its edge is the
/// true horizon at any attitude), seeded ground patches and finer cells near the camera,
/// tracks and the take-off zone, things outside the arena, the nets (cords where the mesh is
/// resolved, a see-through darkening of the cords' coverage where it is not), then poles,
/// balloons, distractors and other UAVs sorted by depth, all shaded by the sun.
/// Then the camera: lens distortion (LensDistortion), motion blur over the exposure
/// (motion_blur.hpp), sensor noise at the gain (SensorNoise), and auto exposure
/// (AutoExposure), which scales the scene's light into levels for the next frame. Every
/// projection goes through perception's PinholeCamera; camera() is the calibrated model,
/// distortion included, that the image agrees with. Spheres are drawn as circles of the
/// exact angular radius asin(r / d); the small elongation of an off-axis sphere is not drawn.
class CameraRenderer {
 public:
  /// The camera's motion during the exposure, relative to the world, expressed in C.
  struct Motion {
    Eigen::Vector3d w_C = Eigen::Vector3d::Zero();
    Eigen::Vector3d v_C = Eigen::Vector3d::Zero();
  };

  /// texture_seed fixes the ground pattern (the same for every camera of a run); noise
  /// draws the sensor noise.
  CameraRenderer(const CameraSpec& spec, const ArenaSpec& arena, std::uint64_t texture_seed,
                 std::mt19937_64 noise);

  /// Renders the scene from the camera pose X_WC at time_s into image (allocated on first
  /// use), with the current exposure, then lets auto exposure choose the next one.
  /// skip_uav_index is the UAV carrying the camera (not drawn).
  void Render(const Eigen::Isometry3d& X_WC, const SceneView& scene, int skip_uav_index,
              const Motion& motion, double time_s, cv::Mat& image);

  /// The calibrated camera model (with distortion) the images agree with.
  const perception::PinholeCamera& camera() const { return camera_; }
  const CameraSpec& spec() const { return spec_; }
  /// Exposure time and analogue gain of the last frame rendered.
  double last_exposure_s() const { return last_exposure_s_; }
  double last_gain() const { return last_gain_; }

 private:
  struct GroundPatch {
    std::vector<Eigen::Vector3d> corners_W;
    double brightness = 1.0;
  };
  /// The image of the scene through the ideal pinhole render_camera().
  void DrawScene(const Eigen::Isometry3d& X_CW, const SceneView& scene, int skip_uav_index,
                 cv::Mat& image);
  /// The sky depends only on which way is up in C, the exposure and the lighting: a gimballed
  /// camera's sky is the same image frame after frame, so it is kept and copied.
  void DrawSky(const Eigen::Isometry3d& X_CW, const LightingSpec& lighting, cv::Mat& image);
  /// Paints the sky into image; returns how many rows from the top hold any sky.
  int PaintSky(const Eigen::Vector3d& up_C, const LightingSpec& lighting, cv::Mat& image) const;
  void DrawGround(const Eigen::Isometry3d& X_CW, const LightingSpec& lighting, cv::Mat& image);
  void DrawGroundCells(const Eigen::Isometry3d& X_CW, const cv::Scalar& lit_ground, cv::Mat& image);
  /// The pentagon of the ground's fine texture in cell (i, j) of its grid (kept once drawn).
  const GroundPatch& GroundCellAt(int i, int j);
  void DrawNets(const Eigen::Isometry3d& X_CW, const LightingSpec& lighting, cv::Mat& image);
  /// One side's net: where its cords are too fine to resolve, the image is darkened towards
  /// cord_level by the mesh's coverage; near the camera its cords go into alpha. Returns
  /// whether any did.
  bool DrawNetSide(const Eigen::Isometry3d& X_CW, const Eigen::Vector3d& a_W,
                   const Eigen::Vector3d& b_W, int cord_level, cv::Mat& image,
                   cv::Mat& alpha) const;
  /// Things outside the arena (behind the nets) or inside it, far to near.
  void DrawObjects(const Eigen::Isometry3d& X_CW, const SceneView& scene, int skip_uav_index,
                   bool outside_arena, cv::Mat& image) const;
  void DrawDistractor(const Eigen::Isometry3d& X_CW, const DistractorSpec& d,
                      const LightingSpec& lighting, cv::Mat& image) const;
  void DrawSphere(const Eigen::Vector3d& p_C, double radius_m, const Colour& albedo,
                  const Eigen::Vector3d& to_sun_C, const LightingSpec& lighting,
                  cv::Mat& image) const;
  /// Fills the visible faces of a box D of the given size, centred on D's origin, each
  /// shaded by the sun.
  void DrawBox(const Eigen::Isometry3d& X_CD, const Eigen::Vector3d& size_m, const Colour& albedo,
               const Eigen::Vector3d& to_sun_C, const LightingSpec& lighting, cv::Mat& image) const;
  /// An upright cylinder D (axis along D's z) as the hull of its end circles, and its top.
  void DrawCylinder(const Eigen::Isometry3d& X_CD, double radius_m, double height_m,
                    const Colour& albedo, const Eigen::Vector3d& to_sun_C,
                    const LightingSpec& lighting, cv::Mat& image) const;
  /// BGR levels of a surface of this albedo under this irradiance (see LightingSpec), at the
  /// frame's exposure.
  cv::Scalar Shade(const Colour& albedo, double irradiance) const;
  /// A convex polygon (world points) clipped to the view frustum, in render-camera pixels
  /// (fewer than three when nothing is in view); valid until the next call.
  const std::vector<Eigen::Vector2d>& ClipAndProject_px(
      const Eigen::Isometry3d& X_CW, const std::vector<Eigen::Vector3d>& p_W) const;
  /// Clips a convex polygon (world points) to the view frustum and fills its image.
  void FillPolygon_W(const Eigen::Isometry3d& X_CW, const std::vector<Eigen::Vector3d>& p_W,
                     const cv::Scalar& colour, cv::Mat& image) const;
  /// As FillPolygon_W, but moves the pixels towards level by alpha / 256 (BlendConvexPolygon).
  void BlendPolygon_W(const Eigen::Isometry3d& X_CW, const std::vector<Eigen::Vector3d>& p_W,
                      int level, int alpha, cv::Mat& image) const;
  /// A segment width_m wide; with coverage, a segment thinner than a pixel is drawn a pixel
  /// wide with its colour scaled by the fraction of the pixel it covers.
  void DrawSegment_W(const Eigen::Isometry3d& X_CW, const Eigen::Vector3d& a_W,
                     const Eigen::Vector3d& b_W, double width_m, const cv::Scalar& colour,
                     cv::Mat& image, bool coverage = false) const;

  CameraSpec spec_;
  ArenaSpec arena_;
  std::uint64_t texture_seed_ = 0;
  perception::PinholeCamera camera_;
  /// Present when the lens distorts: the scene is drawn through its ideal camera.
  std::optional<LensDistortion> lens_;
  AutoExposure exposure_;
  SensorNoise noise_;
  /// Inward normals of the four side planes of the ideal camera's view frustum, in C.
  std::vector<Eigen::Vector3d> frustum_normals_C_;
  std::vector<GroundPatch> patches_;
  std::unordered_map<std::uint64_t, GroundPatch> ground_cells_;
  /// Levels per level of reference radiance for the frame being drawn.
  double exposure_scale_ = 1.0;
  double last_exposure_s_ = 0.0;
  double last_gain_ = 1.0;
  cv::Mat ideal_image_;
  cv::Mat net_alpha_;
  cv::Mat sky_;
  /// What sky_ was painted for, and the rows [0, sky_rows_) it holds sky in.
  Eigen::Vector3d sky_up_C_ = Eigen::Vector3d::Zero();
  double sky_scale_ = 0.0;
  Colour sky_zenith_;
  Colour sky_horizon_;
  int sky_rows_ = 0;
  cv::Mat blur_scratch_;

  const perception::PinholeCamera& render_camera() const {
    return lens_ ? lens_->ideal() : camera_;
  }
};

}  // namespace talon::sim
