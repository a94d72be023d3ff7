#include "sim/camera_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.hpp"
#include "sim/convex_fill.hpp"
#include "sim/motion_blur.hpp"

namespace talon::sim {
namespace {

using perception::CameraIntrinsics;
using perception::PinholeCamera;

constexpr double kNear_m = 0.05;
constexpr int kShift = 4;  // fillPoly and circle take sub-pixel coordinates in 1/16 px
constexpr double kSubPixel = 1 << kShift;

PinholeCamera Calibrated(const CameraSpec& spec) {
  CameraIntrinsics k =
      CameraIntrinsics::FromHorizontalFov(spec.width_px, spec.height_px, spec.hfov_rad);
  k.distortion = spec.distortion;
  return PinholeCamera(k);
}

cv::Point ToFixed(const Eigen::Vector2d& pixel) {
  // Far-off vertices are clamped so fixed-point coordinates cannot overflow.
  const double limit = 1e5;
  return cv::Point(static_cast<int>(std::lround(std::clamp(pixel.x(), -limit, limit) * kSubPixel)),
                   static_cast<int>(std::lround(std::clamp(pixel.y(), -limit, limit) * kSubPixel)));
}

// Sutherland-Hodgman: keeps the part of polygon where n . p + d >= 0.
void ClipAgainst(const Eigen::Vector3d& n, double d, std::vector<Eigen::Vector3d>& polygon,
                 std::vector<Eigen::Vector3d>& scratch) {
  scratch.clear();
  const std::size_t count = polygon.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d& a = polygon[i];
    const Eigen::Vector3d& b = polygon[(i + 1) % count];
    const double da = n.dot(a) + d;
    const double db = n.dot(b) + d;
    if (da >= 0) scratch.push_back(a);
    if ((da >= 0) != (db >= 0)) scratch.push_back(a + (b - a) * (da / (da - db)));
  }
  polygon.swap(scratch);
}

// The mean level over all channels, from every fourth pixel of every fourth row: what a
// camera's exposure control meters.
double MeanLevel(const cv::Mat& image) {
  std::uint64_t sum = 0;
  std::uint64_t count = 0;
  for (int row = 0; row < image.rows; row += 4) {
    const std::uint8_t* pixel = image.ptr<std::uint8_t>(row);
    for (int col = 0; col < image.cols; col += 4) {
      sum += pixel[3 * col] + pixel[3 * col + 1] + pixel[3 * col + 2];
      count += 3;
    }
  }
  return count > 0 ? static_cast<double>(sum) / static_cast<double>(count) : 0.0;
}

}  // namespace

CameraRenderer::CameraRenderer(const CameraSpec& spec, const ArenaSpec& arena,
                               std::uint64_t texture_seed, std::mt19937_64 noise)
    : spec_(spec),
      arena_(arena),
      texture_seed_(texture_seed),
      camera_(Calibrated(spec)),
      exposure_(spec),
      noise_(spec.read_noise_std, spec.electrons_per_level, spec.width_px, spec.height_px,
             std::move(noise)) {
  if (!spec.distortion.IsZero()) lens_.emplace(camera_);
  // Side planes of the frustum through the ideal image's edges, a pixel outside so the fill
  // covers the border.
  const PinholeCamera& ideal = render_camera();
  const double w = ideal.intrinsics().width_px + 0.5;
  const double h = ideal.intrinsics().height_px + 0.5;
  const Eigen::Vector3d corners[4] = {ideal.PixelToRay_C({-1.5, -1.5}),
                                      ideal.PixelToRay_C({w, -1.5}), ideal.PixelToRay_C({w, h}),
                                      ideal.PixelToRay_C({-1.5, h})};
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector3d n = corners[i].cross(corners[(i + 1) % 4]);
    if (n.z() < 0) n = -n;
    frustum_normals_C_.push_back(n.normalized());
  }
  // The ground's seeded patches: darker and lighter fields around and inside the arena.
  std::mt19937_64 texture(texture_seed ^ 0x67726f756e64ULL);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double margin_m = 60.0;
  for (int i = 0; i < 160; ++i) {
    const Eigen::Vector3d centre(-margin_m + unit(texture) * (arena.length_m + 2 * margin_m),
                                 -margin_m + unit(texture) * (arena.width_m + 2 * margin_m), 0);
    const double size_m = 2.0 + 7.0 * unit(texture);
    const double angle_rad = 3.14159 * unit(texture);
    GroundPatch patch;
    for (int k = 0; k < 5; ++k) {
      const double a = angle_rad + k * 2.0 * 3.14159265 / 5.0;
      const double r = size_m * (0.6 + 0.4 * unit(texture));
      patch.corners_W.push_back(centre + r * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
    }
    patch.brightness = 0.8 + 0.35 * unit(texture);
    patches_.push_back(std::move(patch));
  }
}

void CameraRenderer::Render(const Eigen::Isometry3d& X_WC, const SceneView& scene,
                            int skip_uav_index, const Motion& motion, double time_s,
                            cv::Mat& image) {
  TALON_SIM_CHECK(X_WC.matrix().allFinite() && motion.w_C.allFinite() && motion.v_C.allFinite());
  last_exposure_s_ = exposure_.exposure_s();
  last_gain_ = exposure_.gain();
  exposure_scale_ = exposure_.RadianceScale();
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  image.create(spec_.height_px, spec_.width_px, CV_8UC3);
  if (lens_) {
    const CameraIntrinsics& ideal = lens_->ideal().intrinsics();
    ideal_image_.create(ideal.height_px, ideal.width_px, CV_8UC3);
    DrawScene(X_CW, scene, skip_uav_index, ideal_image_);
    lens_->Apply(ideal_image_, image);
  } else {
    DrawScene(X_CW, scene, skip_uav_index, image);
  }
  if (spec_.motion_blur) {
    const Eigen::Vector2d blur_px = BlurVector_px(camera_.intrinsics().fx_px, motion.w_C,
                                                  motion.v_C, spec_.blur_depth_m, last_exposure_s_);
    ApplyMotionBlur(blur_px, image, blur_scratch_);
  }
  const double mean_level = MeanLevel(image);
  noise_.Apply(last_gain_, image);
  exposure_.Update(time_s, mean_level);
}

void CameraRenderer::DrawScene(const Eigen::Isometry3d& X_CW, const SceneView& scene,
                               int skip_uav_index, cv::Mat& image) {
  DrawSky(X_CW, scene.lighting, image);
  DrawGround(X_CW, scene.lighting, image);
  DrawObjects(X_CW, scene, skip_uav_index, /*outside_arena=*/true, image);
  DrawNets(X_CW, scene.lighting, image);
  DrawObjects(X_CW, scene, skip_uav_index, /*outside_arena=*/false, image);
}

cv::Scalar CameraRenderer::Shade(const Colour& albedo, double irradiance) const {
  const double k = irradiance * exposure_scale_;
  return cv::Scalar(albedo.b * k, albedo.g * k, albedo.r * k);
}

const std::vector<Eigen::Vector2d>& CameraRenderer::ClipAndProject_px(
    const Eigen::Isometry3d& X_CW, const std::vector<Eigen::Vector3d>& p_W) const {
  thread_local std::vector<Eigen::Vector3d> polygon;
  thread_local std::vector<Eigen::Vector3d> scratch;
  thread_local std::vector<Eigen::Vector2d> points_px;
  polygon.clear();
  points_px.clear();
  for (const Eigen::Vector3d& p : p_W)
    polygon.push_back(X_CW * p);
  // A plane every vertex is on the inner side of clips nothing (most polygons in view).
  const auto inside = [&](const Eigen::Vector3d& n, double d) {
    return std::all_of(polygon.begin(), polygon.end(),
                       [&](const Eigen::Vector3d& p) { return n.dot(p) + d >= 0; });
  };
  if (!inside(Eigen::Vector3d::UnitZ(), -kNear_m)) {
    ClipAgainst(Eigen::Vector3d::UnitZ(), -kNear_m, polygon, scratch);
  }
  for (const Eigen::Vector3d& n : frustum_normals_C_) {
    if (polygon.size() < 3) return points_px;
    if (!inside(n, 0.0)) ClipAgainst(n, 0.0, polygon, scratch);
  }
  if (polygon.size() < 3) return points_px;
  for (const Eigen::Vector3d& p_C : polygon)
    points_px.push_back(*render_camera().ProjectToPixel(p_C));
  return points_px;
}

void CameraRenderer::FillPolygon_W(const Eigen::Isometry3d& X_CW,
                                   const std::vector<Eigen::Vector3d>& p_W,
                                   const cv::Scalar& colour, cv::Mat& image) const {
  FillConvexPolygon(image, ClipAndProject_px(X_CW, p_W), colour);
}

void CameraRenderer::BlendPolygon_W(const Eigen::Isometry3d& X_CW,
                                    const std::vector<Eigen::Vector3d>& p_W, int level, int alpha,
                                    cv::Mat& image) const {
  BlendConvexPolygon(image, ClipAndProject_px(X_CW, p_W), level, alpha);
}

void CameraRenderer::DrawSegment_W(const Eigen::Isometry3d& X_CW, const Eigen::Vector3d& a_W,
                                   const Eigen::Vector3d& b_W, double width_m,
                                   const cv::Scalar& colour, cv::Mat& image, bool coverage) const {
  Eigen::Vector3d a = X_CW * a_W;
  Eigen::Vector3d b = X_CW * b_W;
  if (a.z() < kNear_m && b.z() < kNear_m) return;
  if (a.z() < kNear_m) a = b + (a - b) * ((b.z() - kNear_m) / (b.z() - a.z()));
  if (b.z() < kNear_m) b = a + (b - a) * ((a.z() - kNear_m) / (a.z() - b.z()));
  if (a.z() > b.z()) std::swap(a, b);
  // A segment receding from the camera (a rope along the net) narrows with depth: draw it in
  // pieces over which the depth grows by at most half, each as wide as its near end.
  constexpr double kDepthGrowth = 1.5;
  constexpr int kMaxThickness_px = 60;
  const double fx = render_camera().intrinsics().fx_px;
  while (true) {
    const bool last = b.z() <= kDepthGrowth * a.z();
    const Eigen::Vector3d end =
        last ? b : a + (b - a) * ((kDepthGrowth * a.z() - a.z()) / (b.z() - a.z()));
    const double width_px = fx * width_m / a.z();
    const int thickness = std::clamp(static_cast<int>(std::lround(width_px)), 1, kMaxThickness_px);
    const cv::Scalar shade = coverage && width_px < 1.0 ? colour * width_px : colour;
    cv::line(image, ToFixed(*render_camera().ProjectToPixel(a)),
             ToFixed(*render_camera().ProjectToPixel(end)), shade, thickness, cv::LINE_8, kShift);
    if (last) return;
    a = end;
  }
}

}  // namespace talon::sim
