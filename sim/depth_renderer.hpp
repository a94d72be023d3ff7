#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <utility>
#include <vector>

#include "perception/camera/pinhole_camera.hpp"
#include "sim/depth_camera_spec.hpp"
#include "sim/depth_ray_casts.hpp"
#include "sim/scene_view.hpp"

namespace talon::sim {

/// Renders a depth camera's image by casting one ray per pixel centre into the scene, then
/// measuring it as stereo would (DepthCameraSpec's noise and invalid pixels). The ground
/// (z = 0) and the four nets are cast analytically at every pixel (a net, row by row, over the
/// columns whose rays can meet it within the range it can be opaque at); every other object is
/// a primitive that only the rays in its projected bounding rectangle test: balloons
/// (spheres), poles and the nets' posts (capsules), distractors (spheres, boxes) and the
/// other UAVs (boxes). A net is a square mesh of cords: at a pixel whose ray meets a net
/// the cords' coverage of the pixel's footprint on the net (the first-order image of the
/// pixel there) is computed exactly for the mesh; at least net_coverage_min the pixel sees
/// the net, below it sees through to what lies behind. Thin things alias as they would
/// for one ray: a 2 cm pole is seen by the pixels whose centre ray passes within its radius.
class DepthRenderer {
 public:
  DepthRenderer(const DepthCameraSpec& spec, const ArenaSpec& arena, std::mt19937_64 noise);

  /// Renders the scene from the camera pose X_WC into depth_m (CV_32FC1, metres, 0 invalid).
  /// skip_uav_index is the UAV carrying the camera (not drawn).
  void Render(const Eigen::Isometry3d& X_WC, const SceneView& scene, int skip_uav_index,
              cv::Mat& depth_m);

  /// The last Render's depth before measurement (no noise, nothing invalidated), row-major;
  /// +infinity where the ray meets no surface. For tests.
  const std::vector<float>& ideal_depth_m() const { return ideal_m_; }
  const perception::PinholeCamera& camera() const { return camera_; }
  const DepthCameraSpec& spec() const { return spec_; }
  /// From now on, every pixel tests every net within range, as the columns the renderer
  /// culls to must agree with (a test compares the two).
  void UseUnculledNets() { cull_nets_ = false; }

 private:
  struct Primitive {
    enum class Kind { kSphere, kCapsule, kBox };
    Kind kind = Kind::kSphere;
    Eigen::Vector3d a_C = Eigen::Vector3d::Zero();  ///< Centre, or the capsule's first end.
    Eigen::Vector3d b_C = Eigen::Vector3d::Zero();  ///< The capsule's other end.
    double radius_m = 0.0;
    Eigen::Isometry3d X_DC = Eigen::Isometry3d::Identity();  ///< A box's frame D.
    Eigen::Vector3d half_m = Eigen::Vector3d::Zero();
    PixelRect rect;
  };
  void CastGroundAndNets(const Eigen::Isometry3d& X_WC);
  /// Where net 0..3 lies: the planes x = 0, x = L, y = 0, y = W.
  double NetPlane_m(int net) const;
  /// The columns [first, last) of the image row whose rays are row_W + x_n[u] R_WC.col(0) that
  /// may meet the net within its opaque range (a superset of those NetDepth counts).
  std::pair<int, int> ColumnsInNetRange(int net, const Eigen::Vector3d& p_WC,
                                        const Eigen::Matrix3d& R_WC,
                                        const Eigen::Vector3d& row_W) const;
  /// The nearest of nearest_m and the net, if opaque there, on the ray d_W; step_u_W and
  /// step_v_W are the ray's change from one pixel to the next across and down.
  float NetDepth(int net, const Eigen::Vector3d& p_WC, const Eigen::Vector3d& d_W,
                 const Eigen::Vector3d& step_u_W, const Eigen::Vector3d& step_v_W,
                 float nearest_m) const;
  void CollectPrimitives(const Eigen::Isometry3d& X_CW, const SceneView& scene, int skip_uav_index);
  void AddSphere(const Eigen::Vector3d& c_C, double radius_m);
  void AddCapsule(const Eigen::Vector3d& a_C, const Eigen::Vector3d& b_C, double radius_m);
  void AddBox(const Eigen::Isometry3d& X_CD, const Eigen::Vector3d& size_m);
  void CastPrimitives();
  void Measure(cv::Mat& depth_m);

  DepthCameraSpec spec_;
  ArenaSpec arena_;
  perception::PinholeCamera camera_;
  std::mt19937_64 noise_;
  /// Normalised coordinates of each pixel column and row: d_C = (x_n[u], y_n[v], 1).
  std::vector<double> x_n_;
  std::vector<double> y_n_;
  std::vector<Eigen::Vector3d> net_posts_W_;
  std::vector<float> ideal_m_;
  std::vector<Primitive> primitives_;
  double noise_per_m2_ = 0.0;
  /// Beyond this range no pixel can see a net (its footprint is too wide for the cords).
  double net_opaque_range_m_ = 0.0;
  /// Per frame: which of the nets x = 0, x = L, y = 0, y = W are within that range.
  std::array<bool, 4> net_near_ = {false, false, false, false};
  bool cull_nets_ = true;
};

}  // namespace talon::sim
