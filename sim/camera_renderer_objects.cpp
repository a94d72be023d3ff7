// CameraRenderer's objects (poles, balloons, distractors, other UAVs) and its image effects.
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
const cv::Scalar kUavColour(45, 45, 50);
const cv::Scalar kPole(185, 185, 185);
const Eigen::Vector3d kToSun_W = Eigen::Vector3d(-0.4, -0.5, 0.77).normalized();

cv::Scalar Bgr(const Colour& c) {
  return cv::Scalar(c.b, c.g, c.r);
}

cv::Scalar Blend(const cv::Scalar& a, const cv::Scalar& b, double k) {
  return a * (1.0 - k) + b * k;
}

struct Item {
  enum class Kind { kBalloon, kDistractor, kUav };
  double depth_m = 0.0;
  Kind kind = Kind::kBalloon;
  int index = 0;
};

}  // namespace

void CameraRenderer::DrawObjects(const Eigen::Isometry3d& X_CW, const SceneView& scene,
                                 int skip_uav_index, cv::Mat& image) const {
  std::vector<Item> items;
  for (std::size_t i = 0; i < scene.balloons.size(); ++i) {
    const double z = (X_CW * scene.balloons[i].p_WT).z();
    items.push_back({z, Item::Kind::kBalloon, static_cast<int>(i)});
  }
  for (std::size_t i = 0; i < scene.distractors.size(); ++i) {
    items.push_back(
        {(X_CW * scene.distractors[i].p_W).z(), Item::Kind::kDistractor, static_cast<int>(i)});
  }
  for (std::size_t i = 0; i < scene.uavs.size(); ++i) {
    if (static_cast<int>(i) == skip_uav_index) continue;
    items.push_back(
        {(X_CW * scene.uavs[i].X_WB.translation()).z(), Item::Kind::kUav, static_cast<int>(i)});
  }
  // Painter's algorithm: far first. Ties keep the scene's order, so output is stable.
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.depth_m > b.depth_m; });
  const Eigen::Vector3d to_sun_C = X_CW.linear() * kToSun_W;
  for (const Item& item : items) {
    switch (item.kind) {
      case Item::Kind::kBalloon: {
        const SceneView::Balloon& balloon = scene.balloons[item.index];
        DrawSegment_W(X_CW, balloon.p_W_base, balloon.p_W_pole_top, 2.0 * balloon.pole_radius_m,
                      kPole, image);
        if (!balloon.popped) {
          DrawSphere(X_CW * balloon.p_WT, balloon.radius_m, Bgr(balloon.colour), to_sun_C, image);
        }
        break;
      }
      case Item::Kind::kDistractor: {
        const DistractorSpec& d = scene.distractors[item.index];
        if (d.shape == DistractorSpec::Shape::kSphere) {
          DrawSphere(X_CW * d.p_W, 0.5 * d.size_m, Bgr(d.colour), to_sun_C, image);
        } else {
          Eigen::Isometry3d X_WD = Eigen::Isometry3d::Identity();
          X_WD.translation() = d.p_W;
          DrawBox(X_CW * X_WD, Eigen::Vector3d::Constant(d.size_m), Bgr(d.colour), image);
        }
        break;
      }
      case Item::Kind::kUav: {
        const SceneView::Uav& uav = scene.uavs[item.index];
        DrawBox(X_CW * uav.X_WB, uav.box_m, kUavColour, image);
        break;
      }
    }
  }
}

void CameraRenderer::DrawSphere(const Eigen::Vector3d& p_C, double radius_m,
                                const cv::Scalar& colour, const Eigen::Vector3d& to_sun_C,
                                cv::Mat& image) const {
  const double distance_m = p_C.norm();
  if (p_C.z() < radius_m + kNear_m || distance_m <= radius_m) return;
  const std::optional<Eigen::Vector2d> centre = camera_.ProjectToPixel(p_C);
  if (!centre) return;
  // The sphere's silhouette subtends asin(r / d); on the axis that is f * tan of it.
  const double half_angle_rad = std::asin(radius_m / distance_m);
  const double radius_px = camera_.intrinsics().fx_px * std::tan(half_angle_rad);
  const double w = image.cols;
  const double h = image.rows;
  if (centre->x() + radius_px < 0 || centre->x() - radius_px > w || centre->y() + radius_px < 0 ||
      centre->y() - radius_px > h) {
    return;
  }
  // Shade as a lit sphere: a dark rim, the lit body offset towards the sun, a highlight.
  Eigen::Vector2d light(to_sun_C.x(), to_sun_C.y());
  light = light.norm() > 1e-6 ? light.normalized() : Eigen::Vector2d(0, -1);
  auto circle = [&](const Eigen::Vector2d& c, double r, const cv::Scalar& shade) {
    if (r < 0.3) return;
    cv::circle(image,
               cv::Point(static_cast<int>(std::lround(c.x() * kSubPixel)),
                         static_cast<int>(std::lround(c.y() * kSubPixel))),
               static_cast<int>(std::lround(r * kSubPixel)), shade, cv::FILLED, cv::LINE_AA,
               kShift);
  };
  circle(*centre, radius_px, colour * 0.55);
  circle(*centre + 0.12 * radius_px * light, 0.84 * radius_px, colour);
  circle(*centre + 0.4 * radius_px * light, 0.3 * radius_px,
         Blend(colour, cv::Scalar(255, 255, 255), 0.45));
}

void CameraRenderer::DrawBox(const Eigen::Isometry3d& X_CD, const Eigen::Vector3d& size_m,
                             const cv::Scalar& colour, cv::Mat& image) const {
  std::vector<cv::Point> corners;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p_D(((k & 1) ? 0.5 : -0.5) * size_m.x(),
                              ((k & 2) ? 0.5 : -0.5) * size_m.y(),
                              ((k & 4) ? 0.5 : -0.5) * size_m.z());
    const Eigen::Vector3d p_C = X_CD * p_D;
    // A box reaching behind the camera is too close to draw honestly as a hull; skip it.
    if (p_C.z() < kNear_m) return;
    const Eigen::Vector2d pixel = *camera_.ProjectToPixel(p_C);
    if (std::abs(pixel.x()) > 1e5 || std::abs(pixel.y()) > 1e5) return;
    corners.emplace_back(static_cast<int>(std::lround(pixel.x() * kSubPixel)),
                         static_cast<int>(std::lround(pixel.y() * kSubPixel)));
  }
  std::vector<cv::Point> hull;
  cv::convexHull(corners, hull);
  cv::fillConvexPoly(image, hull, colour, cv::LINE_AA, kShift);
}

void CameraRenderer::ApplyNoiseAndBlur(const Eigen::Vector3d& w_C, cv::Mat& image) {
  if (spec_.motion_blur) {
    // A point on the axis moves in the image at f * (-w_y, w_x) while the body turns.
    const double fx = camera_.intrinsics().fx_px;
    const Eigen::Vector2d motion_px = fx * spec_.exposure_s * Eigen::Vector2d(-w_C.y(), w_C.x());
    const double length_px = motion_px.norm();
    if (length_px >= 1.5) {
      const int size = std::min(31, static_cast<int>(std::ceil(length_px)) | 1);
      cv::Mat kernel = cv::Mat::zeros(size, size, CV_32F);
      const Eigen::Vector2d direction = motion_px / length_px;
      const double half = 0.5 * (size - 1);
      cv::line(kernel, cv::Point2d(half - direction.x() * half, half - direction.y() * half),
               cv::Point2d(half + direction.x() * half, half + direction.y() * half),
               cv::Scalar(1.0), 1, cv::LINE_AA);
      kernel /= cv::sum(kernel)[0];
      cv::filter2D(image, image, -1, kernel);
    }
  }
  if (spec_.noise_std > 0.0) {
    noise_image_.create(image.rows, image.cols, CV_16SC3);
    cv::RNG rng(noise_());
    rng.fill(noise_image_, cv::RNG::NORMAL, 0.0, spec_.noise_std);
    cv::add(image, noise_image_, image, cv::noArray(), CV_8UC3);
  }
}

}  // namespace talon::sim
