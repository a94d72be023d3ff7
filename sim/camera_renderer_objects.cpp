// CameraRenderer's objects: poles, balloons, distractors and other UAVs, shaded by the sun.
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "sim/camera_renderer.hpp"

namespace talon::sim {
namespace {

constexpr double kNear_m = 0.05;
constexpr int kShift = 4;
constexpr double kSubPixel = 1 << kShift;
constexpr double kPanelThickness_m = 0.03;
const Colour kUavAlbedo{40, 40, 45};
const Colour kPoleAlbedo{165, 165, 165};
const Colour kWhite{255, 255, 255};

struct Item {
  enum class Kind { kBalloon, kDistractor, kUav };
  double depth_m = 0.0;
  Kind kind = Kind::kBalloon;
  int index = 0;
};

cv::Point ToFixed(const Eigen::Vector2d& pixel) {
  return cv::Point(static_cast<int>(std::lround(pixel.x() * kSubPixel)),
                   static_cast<int>(std::lround(pixel.y() * kSubPixel)));
}

Eigen::Isometry3d Pose(const Eigen::Vector3d& p_W, double yaw_rad) {
  Eigen::Isometry3d X_WD = Eigen::Isometry3d::Identity();
  X_WD.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WD.translation() = p_W;
  return X_WD;
}

// Light on a vertical surface seen side-on (a pole, a cylinder's side): half the sun's
// horizontal component, as a round side faces it on average.
double SideIrradiance(const LightingSpec& lighting) {
  return lighting.ambient + 0.5 * lighting.sun_intensity * std::cos(lighting.sun_elevation_rad);
}

}  // namespace

void CameraRenderer::DrawObjects(const Eigen::Isometry3d& X_CW, const SceneView& scene,
                                 int skip_uav_index, bool outside_arena, cv::Mat& image) const {
  std::vector<Item> items;
  if (!outside_arena) {
    for (std::size_t i = 0; i < scene.balloons.size(); ++i) {
      const double z = (X_CW * scene.balloons[i].p_WT).z();
      items.push_back({z, Item::Kind::kBalloon, static_cast<int>(i)});
    }
    for (std::size_t i = 0; i < scene.uavs.size(); ++i) {
      if (static_cast<int>(i) == skip_uav_index) continue;
      items.push_back(
          {(X_CW * scene.uavs[i].X_WB.translation()).z(), Item::Kind::kUav, static_cast<int>(i)});
    }
  }
  for (std::size_t i = 0; i < scene.distractors.size(); ++i) {
    const Eigen::Vector3d& p_W = scene.distractors[i].p_W;
    if (arena_.Contains(p_W.head<2>()) == outside_arena) continue;
    items.push_back({(X_CW * p_W).z(), Item::Kind::kDistractor, static_cast<int>(i)});
  }
  // Painter's algorithm: far first. Ties keep the scene's order, so output is stable.
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.depth_m > b.depth_m; });
  const LightingSpec& lighting = scene.lighting;
  const Eigen::Vector3d to_sun_C = X_CW.linear() * lighting.ToSun_W();
  for (const Item& item : items) {
    switch (item.kind) {
      case Item::Kind::kBalloon: {
        const SceneView::Balloon& balloon = scene.balloons[item.index];
        DrawSegment_W(X_CW, balloon.p_W_base, balloon.p_W_pole_top, 2.0 * balloon.pole_radius_m,
                      Shade(kPoleAlbedo, SideIrradiance(lighting)), image);
        if (!balloon.popped) {
          DrawSphere(X_CW * balloon.p_WT, balloon.radius_m, balloon.colour, to_sun_C, lighting,
                     image);
        }
        break;
      }
      case Item::Kind::kDistractor:
        DrawDistractor(X_CW, scene.distractors[item.index], lighting, image);
        break;
      case Item::Kind::kUav: {
        const SceneView::Uav& uav = scene.uavs[item.index];
        DrawBox(X_CW * uav.X_WB, uav.box_m, kUavAlbedo, to_sun_C, lighting, image);
        break;
      }
    }
  }
}

void CameraRenderer::DrawDistractor(const Eigen::Isometry3d& X_CW, const DistractorSpec& d,
                                    const LightingSpec& lighting, cv::Mat& image) const {
  const Eigen::Vector3d to_sun_C = X_CW.linear() * lighting.ToSun_W();
  const Eigen::Isometry3d X_CD = X_CW * Pose(d.p_W, d.yaw_rad);
  switch (d.shape) {
    case DistractorSpec::Shape::kSphere:
      DrawSphere(X_CW * d.p_W, 0.5 * d.size_m, d.colour, to_sun_C, lighting, image);
      break;
    case DistractorSpec::Shape::kBox:
      DrawBox(X_CD, {d.size_m, d.size_m, d.Height_m()}, d.colour, to_sun_C, lighting, image);
      break;
    case DistractorSpec::Shape::kCylinder:
      DrawCylinder(X_CD, 0.5 * d.size_m, d.Height_m(), d.colour, to_sun_C, lighting, image);
      break;
    case DistractorSpec::Shape::kPanel:
      DrawBox(X_CD, {kPanelThickness_m, d.size_m, d.Height_m()}, d.colour, to_sun_C, lighting,
              image);
      break;
  }
}

void CameraRenderer::DrawSphere(const Eigen::Vector3d& p_C, double radius_m, const Colour& albedo,
                                const Eigen::Vector3d& to_sun_C, const LightingSpec& lighting,
                                cv::Mat& image) const {
  const double distance_m = p_C.norm();
  if (p_C.z() < radius_m + kNear_m || distance_m <= radius_m) return;
  const std::optional<Eigen::Vector2d> centre = render_camera().ProjectToPixel(p_C);
  if (!centre) return;
  // The sphere's silhouette subtends asin(r / d); on the axis that is f * tan of it.
  const double half_angle_rad = std::asin(radius_m / distance_m);
  const double radius_px = render_camera().intrinsics().fx_px * std::tan(half_angle_rad);
  const double w = image.cols;
  const double h = image.rows;
  if (centre->x() + radius_px < 0 || centre->x() - radius_px > w || centre->y() + radius_px < 0 ||
      centre->y() - radius_px > h) {
    return;
  }
  // Shade as a lit sphere: a rim in shadow, the lit body offset towards the sun, and a
  // highlight. How much of the lit half faces the camera goes with the phase,
  // c = cos(sun, camera) seen from the sphere: c = 1 sun behind the camera, -1 backlit.
  const double c = to_sun_C.dot(-p_C / distance_m);
  const double sun = lighting.sun_intensity;
  const cv::Scalar rim = Shade(albedo, lighting.ambient + 0.2 * sun * std::max(0.0, c));
  const cv::Scalar body = Shade(albedo, lighting.ambient + sun * std::max(0.0, 0.35 + 0.65 * c));
  const double glint = 0.45 * std::max(0.0, 0.3 + 0.7 * c);
  const cv::Scalar highlight = body * (1.0 - glint) + Shade(kWhite, lighting.ambient + sun) * glint;
  Eigen::Vector2d light(to_sun_C.x(), to_sun_C.y());
  light = light.norm() > 1e-6 ? light.normalized() : Eigen::Vector2d(0, -1);
  auto circle = [&](const Eigen::Vector2d& at, double r, const cv::Scalar& shade) {
    if (r < 0.3) return;
    cv::circle(image, ToFixed(at), static_cast<int>(std::lround(r * kSubPixel)), shade, cv::FILLED,
               cv::LINE_AA, kShift);
  };
  circle(*centre, radius_px, rim);
  circle(*centre + 0.12 * radius_px * light, 0.84 * radius_px, body);
  circle(*centre + 0.4 * radius_px * light, 0.3 * radius_px, highlight);
}

void CameraRenderer::DrawBox(const Eigen::Isometry3d& X_CD, const Eigen::Vector3d& size_m,
                             const Colour& albedo, const Eigen::Vector3d& to_sun_C,
                             const LightingSpec& lighting, cv::Mat& image) const {
  Eigen::Vector3d p_C[8];
  cv::Point pixel[8];
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p_D(((k & 1) ? 0.5 : -0.5) * size_m.x(),
                              ((k & 2) ? 0.5 : -0.5) * size_m.y(),
                              ((k & 4) ? 0.5 : -0.5) * size_m.z());
    p_C[k] = X_CD * p_D;
    // A box reaching behind the camera is too close to draw honestly; skip it.
    if (p_C[k].z() < kNear_m) return;
    const Eigen::Vector2d px = *render_camera().ProjectToPixel(p_C[k]);
    if (std::abs(px.x()) > 1e5 || std::abs(px.y()) > 1e5) return;
    pixel[k] = ToFixed(px);
  }
  // Each face: its axis, its side, and its corners in order round it. A convex box's faces
  // that face the camera never overlap, so their order does not matter.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = 1 << ((axis + 1) % 3);
    const int v = 1 << ((axis + 2) % 3);
    for (const int side : {0, 1}) {
      const int base = side != 0 ? 1 << axis : 0;
      const int corners[4] = {base, base | u, base | u | v, base | v};
      const Eigen::Vector3d n_C = X_CD.linear().col(axis) * (side != 0 ? 1.0 : -1.0);
      const Eigen::Vector3d centre_C =
          0.25 * (p_C[corners[0]] + p_C[corners[1]] + p_C[corners[2]] + p_C[corners[3]]);
      if (n_C.dot(centre_C) >= 0.0) continue;  // faces away from the camera
      const cv::Point quad[4] = {pixel[corners[0]], pixel[corners[1]], pixel[corners[2]],
                                 pixel[corners[3]]};
      const double irradiance =
          lighting.ambient + lighting.sun_intensity * std::max(0.0, n_C.dot(to_sun_C));
      cv::fillConvexPoly(image, quad, 4, Shade(albedo, irradiance), cv::LINE_AA, kShift);
    }
  }
}

void CameraRenderer::DrawCylinder(const Eigen::Isometry3d& X_CD, double radius_m, double height_m,
                                  const Colour& albedo, const Eigen::Vector3d& to_sun_C,
                                  const LightingSpec& lighting, cv::Mat& image) const {
  constexpr int kSides = 20;
  std::vector<cv::Point> outline;
  std::vector<cv::Point> top;
  for (int end = 0; end < 2; ++end) {
    for (int k = 0; k < kSides; ++k) {
      const double a = 6.283185307179586 * k / kSides;
      const Eigen::Vector3d p_C =
          X_CD *
          Eigen::Vector3d(radius_m * std::cos(a), radius_m * std::sin(a), (end - 0.5) * height_m);
      if (p_C.z() < kNear_m) return;  // too close to draw honestly
      const Eigen::Vector2d px = *render_camera().ProjectToPixel(p_C);
      if (std::abs(px.x()) > 1e5 || std::abs(px.y()) > 1e5) return;
      outline.push_back(ToFixed(px));
      if (end == 1) top.push_back(outline.back());
    }
  }
  // A cylinder is convex: its silhouette is the hull of its two end circles.
  std::vector<cv::Point> hull;
  cv::convexHull(outline, hull);
  cv::fillConvexPoly(image, hull, Shade(albedo, SideIrradiance(lighting)), cv::LINE_AA, kShift);
  const Eigen::Vector3d axis_C = X_CD.linear().col(2);
  const Eigen::Vector3d top_C = X_CD * Eigen::Vector3d(0, 0, 0.5 * height_m);
  if (axis_C.dot(top_C) < 0.0) {  // the camera looks down on the top
    const double irradiance =
        lighting.ambient + lighting.sun_intensity * std::max(0.0, axis_C.dot(to_sun_C));
    cv::fillConvexPoly(image, top, Shade(albedo, irradiance), cv::LINE_AA, kShift);
  }
}

}  // namespace talon::sim
