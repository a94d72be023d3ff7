#include "sim/camera_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.hpp"

namespace talon::sim {
namespace {

using perception::CameraIntrinsics;
using perception::PinholeCamera;

constexpr double kNear_m = 0.05;
constexpr double kGroundExtent_m = 5000.0;
constexpr double kDetailRange_m = 300.0;
constexpr int kShift = 4;  // fillPoly and circle take sub-pixel coordinates in 1/16 px
constexpr double kSubPixel = 1 << kShift;

const cv::Scalar kSkyTop(235, 190, 140);  // BGR: a clear blue
const cv::Scalar kSkyHaze(245, 230, 215);
const cv::Scalar kGround(95, 140, 150);  // sandy olive
const cv::Scalar kTrack(80, 115, 125);
const cv::Scalar kTakeoff(200, 200, 200);
const cv::Scalar kNet(60, 60, 60);

cv::Scalar Scale(const cv::Scalar& c, double k) {
  return cv::Scalar(std::min(255.0, c[0] * k), std::min(255.0, c[1] * k),
                    std::min(255.0, c[2] * k));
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

std::vector<Eigen::Vector3d> Rectangle_W(double x0, double y0, double x1, double y1) {
  return {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
}

}  // namespace

CameraRenderer::CameraRenderer(const CameraSpec& spec, const ArenaSpec& arena,
                               std::uint64_t texture_seed, std::mt19937_64 noise)
    : spec_(spec),
      arena_(arena),
      camera_(CameraIntrinsics::FromHorizontalFov(spec.width_px, spec.height_px, spec.hfov_rad)),
      noise_(std::move(noise)) {
  // Side planes of the frustum through the image's edges, a pixel outside so the fill
  // covers the border.
  const double w = spec.width_px + 0.5;
  const double h = spec.height_px + 0.5;
  const Eigen::Vector3d corners[4] = {camera_.PixelToRay_C({-1.5, -1.5}),
                                      camera_.PixelToRay_C({w, -1.5}), camera_.PixelToRay_C({w, h}),
                                      camera_.PixelToRay_C({-1.5, h})};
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
    patch.colour = Scale(kGround, 0.8 + 0.35 * unit(texture));
    patches_.push_back(std::move(patch));
  }
}

void CameraRenderer::FillPolygon_W(const Eigen::Isometry3d& X_CW,
                                   const std::vector<Eigen::Vector3d>& p_W,
                                   const cv::Scalar& colour, cv::Mat& image) const {
  thread_local std::vector<Eigen::Vector3d> polygon;
  thread_local std::vector<Eigen::Vector3d> scratch;
  thread_local std::vector<cv::Point> points;
  polygon.clear();
  for (const Eigen::Vector3d& p : p_W)
    polygon.push_back(X_CW * p);
  ClipAgainst(Eigen::Vector3d::UnitZ(), -kNear_m, polygon, scratch);
  for (const Eigen::Vector3d& n : frustum_normals_C_) {
    if (polygon.size() < 3) return;
    ClipAgainst(n, 0.0, polygon, scratch);
  }
  if (polygon.size() < 3) return;
  points.clear();
  for (const Eigen::Vector3d& p_C : polygon)
    points.push_back(ToFixed(*camera_.ProjectToPixel(p_C)));
  const cv::Point* data = points.data();
  const int count = static_cast<int>(points.size());
  cv::fillPoly(image, &data, &count, 1, colour, cv::LINE_8, kShift);
}

void CameraRenderer::DrawSegment_W(const Eigen::Isometry3d& X_CW, const Eigen::Vector3d& a_W,
                                   const Eigen::Vector3d& b_W, double width_m,
                                   const cv::Scalar& colour, cv::Mat& image) const {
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
  const double fx = camera_.intrinsics().fx_px;
  while (true) {
    const bool last = b.z() <= kDepthGrowth * a.z();
    const Eigen::Vector3d end =
        last ? b : a + (b - a) * ((kDepthGrowth * a.z() - a.z()) / (b.z() - a.z()));
    const int thickness =
        std::clamp(static_cast<int>(std::lround(fx * width_m / a.z())), 1, kMaxThickness_px);
    cv::line(image, ToFixed(*camera_.ProjectToPixel(a)), ToFixed(*camera_.ProjectToPixel(end)),
             colour, thickness, cv::LINE_8, kShift);
    if (last) return;
    a = end;
  }
}

void CameraRenderer::Render(const Eigen::Isometry3d& X_WC, const SceneView& scene,
                            int skip_uav_index, const Eigen::Vector3d& w_C, cv::Mat& image) {
  TALON_SIM_CHECK(X_WC.matrix().allFinite());
  image.create(spec_.height_px, spec_.width_px, CV_8UC3);
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  DrawSkyAndGround(X_CW, image);
  DrawGroundDetail(X_CW, image);
  DrawNets(X_CW, image);
  DrawObjects(X_CW, scene, skip_uav_index, image);
  ApplyNoiseAndBlur(w_C, image);
}

void CameraRenderer::DrawSkyAndGround(const Eigen::Isometry3d& X_CW, cv::Mat& image) const {
  image.setTo(kSkyTop);
  // A hazy band just above the horizon: the region of directions below 4 degrees of
  // elevation, as a fan of far points around the camera.
  const Eigen::Vector3d p_WC = X_CW.inverse().translation();
  const Eigen::Vector3d forward_W = X_CW.linear().row(2).transpose();
  const double heading_rad = std::atan2(forward_W.y(), forward_W.x());
  constexpr double kFar_m = 1e4;
  std::vector<Eigen::Vector3d> haze;
  for (int k = -4; k <= 4; ++k) {
    const double a = heading_rad + k * 0.4;
    haze.push_back(p_WC + kFar_m * Eigen::Vector3d(std::cos(a), std::sin(a), 0.07));
  }
  for (int k = 4; k >= -4; k -= 2) {
    const double a = heading_rad + k * 0.4;
    haze.push_back(p_WC + kFar_m * Eigen::Vector3d(std::cos(a), std::sin(a), -1.0));
  }
  FillPolygon_W(X_CW, haze, kSkyHaze, image);
  const double e = kGroundExtent_m;
  FillPolygon_W(X_CW, Rectangle_W(p_WC.x() - e, p_WC.y() - e, p_WC.x() + e, p_WC.y() + e), kGround,
                image);
}

void CameraRenderer::DrawGroundDetail(const Eigen::Isometry3d& X_CW, cv::Mat& image) const {
  const Eigen::Vector3d p_WC = X_CW.inverse().translation();
  if (p_WC.z() <= 0.0) return;
  for (const GroundPatch& patch : patches_) {
    if ((patch.corners_W[0] - p_WC).head<2>().norm() > kDetailRange_m) continue;
    FillPolygon_W(X_CW, patch.corners_W, patch.colour, image);
  }
  // Tracks every 10 m give the ground a perspective grid.
  const double half_m = 0.3;
  for (double x = 0.0; x <= arena_.length_m + 1e-9; x += 10.0) {
    FillPolygon_W(X_CW, Rectangle_W(x - half_m, -30.0, x + half_m, arena_.width_m + 30.0), kTrack,
                  image);
  }
  for (double y = 0.0; y <= arena_.width_m + 1e-9; y += 10.0) {
    FillPolygon_W(X_CW, Rectangle_W(-30.0, y - half_m, arena_.length_m + 30.0, y + half_m), kTrack,
                  image);
  }
  const Eigen::Vector2d& t0 = arena_.takeoff_min_W;
  const Eigen::Vector2d t1 = t0 + arena_.takeoff_size_m;
  FillPolygon_W(X_CW, Rectangle_W(t0.x(), t0.y(), t1.x(), t1.y()), kTakeoff, image);
}

void CameraRenderer::DrawNets(const Eigen::Isometry3d& X_CW, cv::Mat& image) const {
  const double L = arena_.length_m;
  const double W = arena_.width_m;
  const double H = arena_.height_m;
  const Eigen::Vector3d corners[4] = {{0, 0, 0}, {L, 0, 0}, {L, W, 0}, {0, W, 0}};
  for (int side = 0; side < 4; ++side) {
    const Eigen::Vector3d& a = corners[side];
    const Eigen::Vector3d& b = corners[(side + 1) % 4];
    const int posts = std::max(1, static_cast<int>(std::lround((b - a).norm() / 10.0)));
    for (int k = 0; k < posts; ++k) {
      const Eigen::Vector3d foot = a + (b - a) * (static_cast<double>(k) / posts);
      DrawSegment_W(X_CW, foot, foot + Eigen::Vector3d(0, 0, H), 0.1, kNet, image);
    }
    for (const double z : {0.5 * H, H}) {
      DrawSegment_W(X_CW, a + Eigen::Vector3d(0, 0, z), b + Eigen::Vector3d(0, 0, z), 0.03, kNet,
                    image);
    }
  }
}

}  // namespace talon::sim
