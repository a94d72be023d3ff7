#include "sphere_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace talon::perception::testing {
namespace {

cv::Vec3d BackgroundColour(Background background, double row, double horizon_row, int height,
                           double noise) {
  const bool sky =
      background == Background::kSky || (background == Background::kHorizon && row < horizon_row);
  if (sky) {
    // Pale near the horizon, deeper blue above.
    const double bottom = background == Background::kHorizon ? horizon_row : height;
    const double t = std::clamp(row / std::max(1.0, bottom), 0.0, 1.0);
    const cv::Vec3d high(235, 185, 140);
    const cv::Vec3d low(242, 226, 210);
    return high * (1 - t) + low * t + cv::Vec3d(noise, noise, noise);
  }
  return cv::Vec3d(110, 150, 182) + cv::Vec3d(noise, 1.1 * noise, 1.2 * noise);
}

}  // namespace

Eigen::Vector3d PointOffAxis(double range_m, double off_axis_rad, double direction_rad) {
  return range_m * Eigen::Vector3d(std::sin(off_axis_rad) * std::cos(direction_rad),
                                   std::sin(off_axis_rad) * std::sin(direction_rad),
                                   std::cos(off_axis_rad));
}

cv::Rect2d TrueSphereBox(const PinholeCamera& camera, const Eigen::Vector3d& p_CT,
                         double radius_m) {
  // The silhouette is the image of the tangent circle: centre c' = c (1 - R^2/L^2),
  // radius r' = R sqrt(1 - R^2/L^2), in the plane normal to c.
  const double range = p_CT.norm();
  const Eigen::Vector3d axis = p_CT / range;
  const Eigen::Vector3d helper =
      std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = axis.cross(helper).normalized();
  const Eigen::Vector3d e2 = axis.cross(e1);
  const double k = 1 - radius_m * radius_m / (range * range);
  const Eigen::Vector3d centre = p_CT * k;
  const double circle_radius = radius_m * std::sqrt(k);
  double min_u = std::numeric_limits<double>::max(), min_v = min_u;
  double max_u = -min_u, max_v = -min_u;
  for (int i = 0; i < 3600; ++i) {
    const double t = 2 * std::numbers::pi * i / 3600;
    const auto pixel =
        camera.ProjectToPixel(centre + circle_radius * (std::cos(t) * e1 + std::sin(t) * e2));
    min_u = std::min(min_u, pixel->x());
    max_u = std::max(max_u, pixel->x());
    min_v = std::min(min_v, pixel->y());
    max_v = std::max(max_v, pixel->y());
  }
  return {min_u, min_v, max_u - min_u, max_v - min_v};
}

cv::Mat RenderScene(const PinholeCamera& camera, const std::vector<SceneBalloon>& balloons,
                    const SceneOptions& options) {
  const auto& k = camera.intrinsics();
  cv::Mat image(k.height_px, k.width_px, CV_8UC3);
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> noise(0.0, options.noise_std);
  std::vector<double> noise_field(static_cast<std::size_t>(k.width_px) * k.height_px);
  for (double& n : noise_field)
    n = noise(rng);
  for (int row = 0; row < k.height_px; ++row) {
    for (int col = 0; col < k.width_px; ++col) {
      const double n = noise_field[static_cast<std::size_t>(row) * k.width_px + col];
      const cv::Vec3d c =
          BackgroundColour(options.background, row, options.horizon_row_px, k.height_px, n);
      image.at<cv::Vec3b>(row, col) =
          cv::Vec3b(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]),
                    cv::saturate_cast<uchar>(c[2]));
    }
  }
  const Eigen::Vector3d light_C = Eigen::Vector3d(0.2, -1.0, -0.4).normalized();
  const int s = std::max(1, options.supersample);
  // Far balloons first, so nearer ones paint over them.
  std::vector<SceneBalloon> far_first = balloons;
  std::sort(far_first.begin(), far_first.end(), [](const SceneBalloon& a, const SceneBalloon& b) {
    return a.p_CT.norm() > b.p_CT.norm();
  });
  for (const auto& balloon : far_first) {
    const cv::Rect2d box = TrueSphereBox(camera, balloon.p_CT, balloon.radius_m);
    const int u0 = std::max(0, static_cast<int>(std::floor(box.x)) - 1);
    const int v0 = std::max(0, static_cast<int>(std::floor(box.y)) - 1);
    const int u1 = std::min(k.width_px - 1, static_cast<int>(std::ceil(box.x + box.width)) + 1);
    const int v1 = std::min(k.height_px - 1, static_cast<int>(std::ceil(box.y + box.height)) + 1);
    for (int row = v0; row <= v1; ++row) {
      for (int col = u0; col <= u1; ++col) {
        cv::Vec3d sum(0, 0, 0);
        int hits = 0;
        for (int sy = 0; sy < s; ++sy) {
          for (int sx = 0; sx < s; ++sx) {
            const Eigen::Vector2d pixel(col - 0.5 + (sx + 0.5) / s, row - 0.5 + (sy + 0.5) / s);
            const Eigen::Vector3d ray = camera.PixelToRay_C(pixel);
            const double along = ray.dot(balloon.p_CT);
            const Eigen::Vector3d closest = along * ray - balloon.p_CT;
            const double d2 = closest.squaredNorm();
            const double r2 = balloon.radius_m * balloon.radius_m;
            if (along <= 0 || d2 > r2) continue;
            const double t_hit = along - std::sqrt(r2 - d2);
            const Eigen::Vector3d normal = (t_hit * ray - balloon.p_CT) / balloon.radius_m;
            const double shade = 0.8 + 0.2 * std::max(0.0, normal.dot(light_C));
            sum += balloon.colour_bgr * std::min(1.0, shade);
            ++hits;
          }
        }
        if (hits == 0) continue;
        const cv::Vec3b old = image.at<cv::Vec3b>(row, col);
        const double coverage = static_cast<double>(hits) / (s * s);
        const cv::Vec3d mixed =
            sum * (1.0 / (s * s)) + cv::Vec3d(old[0], old[1], old[2]) * (1.0 - coverage);
        image.at<cv::Vec3b>(row, col) =
            cv::Vec3b(cv::saturate_cast<uchar>(mixed[0]), cv::saturate_cast<uchar>(mixed[1]),
                      cv::saturate_cast<uchar>(mixed[2]));
      }
    }
  }
  return image;
}

CameraIntrinsics D435Depth() {
  CameraIntrinsics k = CameraIntrinsics::FromHorizontalFov(212, 120, 87.0 * std::numbers::pi / 180);
  k.fy_px = 60.0 / std::tan(29.0 * std::numbers::pi / 180);
  return k;
}

cv::Mat SphereDepthImage(const CameraIntrinsics& k, const Eigen::Vector3d& p_DT, double radius_m,
                         double background_m, double rim_fraction) {
  cv::Mat depth(k.height_px, k.width_px, CV_32FC1, cv::Scalar(background_m));
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      // The ray z * d, d = (x, y, 1), meets the sphere at the smaller root of
      // |d|^2 z^2 - 2 (d . c) z + |c|^2 - r^2 = 0; it passes |c x d| / |d| from the centre.
      const Eigen::Vector3d d((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px, 1.0);
      if (p_DT.cross(d).norm() / d.norm() > rim_fraction * radius_m) continue;
      const double b = d.dot(p_DT);
      const double h = b * b - d.squaredNorm() * (p_DT.squaredNorm() - radius_m * radius_m);
      if (h < 0) continue;
      depth.at<float>(v, u) = static_cast<float>((b - std::sqrt(h)) / d.squaredNorm());
    }
  }
  return depth;
}

}  // namespace talon::perception::testing
