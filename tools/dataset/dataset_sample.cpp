#include "tools/dataset/dataset_sample.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "sim/seeding.hpp"

namespace talon::tools {
namespace {

using perception::CameraIntrinsics;
using perception::PinholeCamera;

struct NamedColour {
  const char* name;
  sim::Colour colour;
};

// White comes first and most often: it is what the colour detector cannot find.
constexpr std::array<NamedColour, 8> kPalette = {{{"white", {235, 235, 235}},
                                                  {"white", {215, 220, 225}},
                                                  {"red", {200, 30, 35}},
                                                  {"green", {30, 160, 60}},
                                                  {"blue", {40, 70, 190}},
                                                  {"yellow", {225, 200, 40}},
                                                  {"orange", {235, 120, 30}},
                                                  {"pink", {230, 110, 170}}}};

double Uniform(std::mt19937_64& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}

double LogUniform(std::mt19937_64& rng, double a, double b) {
  return std::exp(Uniform(rng, std::log(a), std::log(b)));
}

sim::Colour Jitter(std::mt19937_64& rng, const sim::Colour& c, int amount) {
  auto one = [&](int v) {
    return std::clamp(v + static_cast<int>(std::lround(Uniform(rng, -amount, amount))), 0, 255);
  };
  return {one(c.r), one(c.g), one(c.b)};
}

// Camera looking along heading yaw_rad, tilted down by pitch_rad: C is x right, y down,
// z forward.
Eigen::Matrix3d CameraAttitude(double yaw_rad, double pitch_rad) {
  const Eigen::Vector3d z(std::cos(pitch_rad) * std::cos(yaw_rad),
                          std::cos(pitch_rad) * std::sin(yaw_rad), -std::sin(pitch_rad));
  const Eigen::Vector3d x(std::sin(yaw_rad), -std::cos(yaw_rad), 0.0);
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = x;
  R_WC.col(1) = z.cross(x);
  R_WC.col(2) = z;
  return R_WC;
}

double Overlap(const cv::Rect2d& a, const cv::Rect2d& b) {
  return (a & b).area();
}

void DrawLighting(std::mt19937_64& rng, sim::LightingSpec& lighting) {
  lighting.sun_azimuth_rad = Uniform(rng, 0, 2 * std::numbers::pi);
  lighting.sun_elevation_rad = Uniform(rng, 0.2, 1.4);
  lighting.sun_intensity = Uniform(rng, 0.4, 1.3);
  lighting.ambient = Uniform(rng, 0.15, 0.5);
  lighting.sky_zenith = Jitter(rng, lighting.sky_zenith, 30);
  lighting.sky_horizon = Jitter(rng, lighting.sky_horizon, 20);
}

void DrawCamera(const DatasetParams& params, std::mt19937_64& rng, DatasetSample& sample) {
  sim::CameraSpec& camera = sample.camera;
  camera.width_px = params.width_px;
  camera.height_px = params.height_px;
  camera.hfov_rad = params.hfov_deg * std::numbers::pi / 180.0;
  // A fixed exposure per image, so each image's level is drawn rather than steered back to
  // the target by auto exposure: under- and over-exposed frames are in the set.
  camera.auto_exposure = false;
  camera.exposure_s = camera.reference_exposure_s *
                      LogUniform(rng, params.min_exposure_factor, params.max_exposure_factor);
  camera.read_noise_std = Uniform(rng, 0.0, params.max_read_noise_std);
  camera.motion_blur = true;
  const double w = params.max_rotation_rad_s;
  sample.motion.w_C = Eigen::Vector3d(Uniform(rng, -w, w), Uniform(rng, -w, w), 0.0);
  const sim::ArenaSpec& arena = sample.scene.arena;
  const Eigen::Vector3d p_WC(Uniform(rng, 5.0, arena.length_m - 5.0),
                             Uniform(rng, 5.0, arena.width_m - 5.0), Uniform(rng, 1.2, 7.0));
  sample.X_WC = Eigen::Isometry3d::Identity();
  sample.X_WC.translation() = p_WC;
  sample.X_WC.linear() =
      CameraAttitude(Uniform(rng, 0, 2 * std::numbers::pi), Uniform(rng, -0.05, 0.35));
  sample.texture_seed = rng();
  sample.noise_seed = rng();
}

// A point of the view at pixel (u, v) and range_m, in C.
Eigen::Vector3d PointInView(const PinholeCamera& camera, double u, double v, double range_m) {
  return camera.PixelToRay_C({u, v}) * range_m;
}

// Tries to add one balloon; false when the draw lands outside the arena, underground, or
// overlapping what is there, or too little of it is in the image.
bool TryAddBalloon(const DatasetParams& params, const PinholeCamera& camera, std::mt19937_64& rng,
                   DatasetSample& sample) {
  const double w = params.width_px;
  const double h = params.height_px;
  const double o = params.edge_overhang;
  const double u = Uniform(rng, -0.5 - o * w, w - 0.5 + o * w);
  const double v = Uniform(rng, -0.5 - o * h, h - 0.5 + o * h);
  const double range_m = LogUniform(rng, params.min_range_m, params.max_range_m);
  const double diameter_m = Uniform(rng, params.min_diameter_m, params.max_diameter_m);
  const NamedColour& named = kPalette[rng() % kPalette.size()];
  const sim::Colour colour = Jitter(rng, named.colour, 15);
  const Eigen::Vector3d p_CT = PointInView(camera, u, v, range_m);
  const Eigen::Vector3d p_WT = sample.X_WC * p_CT;
  const double r = 0.5 * diameter_m;
  if (!sample.scene.arena.Contains(p_WT.head<2>(), 1.0) || p_WT.z() < r + 0.3 || p_WT.z() > 9.0) {
    return false;
  }
  const cv::Rect2d box = SphereBox_px(camera, p_CT, r);
  if (box.area() <= 0) return false;
  const cv::Rect2d image(-0.5, -0.5, w, h);
  const cv::Rect2d visible = box & image;
  if (visible.area() < params.min_visible_fraction * box.area() ||
      visible.width < params.min_box_px || visible.height < params.min_box_px) {
    return false;
  }
  for (const DatasetLabel& other : sample.labels) {
    if (Overlap(other.box_px, box) > 0) return false;
  }
  sim::SceneView::Balloon balloon;
  balloon.p_WT = p_WT;
  balloon.radius_m = r;
  balloon.colour = colour;
  balloon.p_W_base = Eigen::Vector3d(p_WT.x(), p_WT.y(), 0.0);
  balloon.p_W_pole_top = p_WT - Eigen::Vector3d(0, 0, r);
  DatasetLabel label;
  label.box_px = visible;
  label.colour_name = named.name;
  label.range_m = p_CT.norm();
  label.diameter_m = diameter_m;
  label.balloon_index = static_cast<int>(sample.scene.balloons.size());
  sample.scene.balloons.push_back(balloon);
  sample.labels.push_back(label);
  return true;
}

// Tries to add one distractor standing on the ground in view; false when its image
// would overlap a balloon's box (it would hide a labelled balloon, or a balloon would hide it).
bool TryAddDistractor(const DatasetParams& params, const PinholeCamera& camera,
                      std::mt19937_64& rng, DatasetSample& sample) {
  sim::DistractorSpec d;
  d.shape = static_cast<sim::DistractorSpec::Shape>(rng() % 4);
  d.size_m = Uniform(rng, 0.3, 1.5);
  d.height_m = Uniform(rng, 0.3, 2.0);
  d.yaw_rad = Uniform(rng, 0, 2 * std::numbers::pi);
  const bool same_colour =
      !sample.scene.balloons.empty() && Uniform(rng, 0, 1) < params.same_colour_distractor_chance;
  d.colour =
      same_colour
          ? Jitter(rng, sample.scene.balloons[rng() % sample.scene.balloons.size()].colour, 20)
          : Jitter(rng, kPalette[rng() % kPalette.size()].colour, 40);
  const double u = Uniform(rng, 0, params.width_px);
  const Eigen::Vector3d ray_W =
      sample.X_WC.linear() * camera.PixelToRay_C({u, params.height_px / 2.0});
  const double range_m = LogUniform(rng, 2.0, 35.0);
  Eigen::Vector3d p_W =
      sample.X_WC.translation() + range_m * Eigen::Vector3d(ray_W.x(), ray_W.y(), 0).normalized();
  if (!sample.scene.arena.Contains(p_W.head<2>(), 0.5)) return false;
  const double half_height_m =
      0.5 * (d.shape == sim::DistractorSpec::Shape::kSphere ? d.size_m : d.Height_m());
  p_W.z() = half_height_m;
  d.p_W = p_W;
  // Its image's bounds from its bounding sphere: conservative, so no overlap is missed.
  const double bound_m = std::sqrt(d.size_m * d.size_m + half_height_m * half_height_m);
  const Eigen::Vector3d p_CD = sample.X_WC.inverse() * p_W;
  if (p_CD.z() < bound_m + 0.1) return false;
  const cv::Rect2d box = SphereBox_px(camera, p_CD, bound_m);
  for (const DatasetLabel& label : sample.labels) {
    if (box.area() <= 0 || Overlap(label.box_px, box) > 0) return false;
  }
  sample.scene.distractors.push_back(d);
  return true;
}

}  // namespace

cv::Rect2d SphereBox_px(const PinholeCamera& camera, const Eigen::Vector3d& p_CT, double radius_m) {
  const double d = p_CT.norm();
  if (!(d > radius_m) || !(p_CT.z() > radius_m + 0.05)) return {};
  // As CameraRenderer::DrawSphere draws it: a circle about the centre's image in the ideal
  // pinhole image (normalised coordinates), of radius tan(asin(r / d)), then through the lens.
  const Eigen::Vector2d centre = p_CT.head<2>() / p_CT.z();
  const double radius = std::tan(std::asin(radius_m / d));
  double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
  constexpr int kPoints = 96;
  for (int k = 0; k < kPoints; ++k) {
    const double t = 2 * std::numbers::pi * k / kPoints;
    const Eigen::Vector2d q = centre + radius * Eigen::Vector2d(std::cos(t), std::sin(t));
    const auto pixel = camera.ProjectToPixel(Eigen::Vector3d(q.x(), q.y(), 1.0));
    if (!pixel) return {};
    u0 = std::min(u0, pixel->x());
    u1 = std::max(u1, pixel->x());
    v0 = std::min(v0, pixel->y());
    v1 = std::max(v1, pixel->y());
  }
  return {u0, v0, u1 - u0, v1 - v0};
}

DatasetSample DrawDatasetSample(const DatasetParams& params, int index) {
  // One stream per image, so image i does not depend on how many draws image i - 1 took.
  std::mt19937_64 rng = sim::MakeNoiseSource(params.seed, "dataset/image" + std::to_string(index));
  DatasetSample sample;
  sample.index = index;
  sample.negative = index % 10 < params.negative_tenths;
  DrawLighting(rng, sample.scene.lighting);
  DrawCamera(params, rng, sample);
  CameraIntrinsics k = CameraIntrinsics::FromHorizontalFov(params.width_px, params.height_px,
                                                           sample.camera.hfov_rad);
  k.distortion = sample.camera.distortion;
  const PinholeCamera camera(k);
  if (!sample.negative) {
    const int wanted = 1 + static_cast<int>(rng() % params.max_balloons);
    // Draws that land outside the arena or off the image are retried; a positive image
    // keeps trying (from a new pose if need be) until it holds a balloon.
    for (int attempt = 0; attempt < 400 && static_cast<int>(sample.labels.size()) < wanted;
         ++attempt) {
      TryAddBalloon(params, camera, rng, sample);
      if (sample.labels.empty() && attempt % 50 == 49) DrawCamera(params, rng, sample);
    }
  }
  const int distractors = static_cast<int>(rng() % (params.max_distractors + 1));
  for (int attempt = 0;
       attempt < 40 && static_cast<int>(sample.scene.distractors.size()) < distractors; ++attempt) {
    TryAddDistractor(params, camera, rng, sample);
  }
  return sample;
}

cv::Mat RenderDatasetSample(const DatasetSample& sample) {
  sim::CameraRenderer renderer(sample.camera, sample.scene.arena, sample.texture_seed,
                               std::mt19937_64(sample.noise_seed));
  cv::Mat image;
  renderer.Render(sample.X_WC, sample.scene, /*skip_uav_index=*/-1, sample.motion, 0.0, image);
  return image;
}

}  // namespace talon::tools
