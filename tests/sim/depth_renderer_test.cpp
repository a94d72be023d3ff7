// DepthRenderer against closed forms: flat ground, a sphere and a net seen head-on, the
// stereo noise's spread, the range limits, depth edges, the carrier's own airframe, seeds.
#include "sim/depth_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "sim/seeding.hpp"

namespace talon::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// Far from the huge arena's nets and posts: only what a test places is in view.
const Eigen::Vector3d kCentre_W(5000.0, 5000.0, 60.0);

ArenaSpec HugeArena() {
  ArenaSpec arena;
  arena.length_m = 10000.0;
  arena.width_m = 10000.0;
  arena.height_m = 20.0;
  return arena;
}

// Odd sizes put a pixel centre on the optical axis; no noise, no random invalid pixels.
DepthCameraSpec Noiseless() {
  DepthCameraSpec spec;
  spec.width_px = 211;
  spec.height_px = 121;
  spec.subpixel_px = 0.0;
  spec.invalid_fraction = 0.0;
  return spec;
}

// Camera at p_WC looking along world +x, its axis pitch_rad below the horizon.
Eigen::Isometry3d LookingAlongX(const Eigen::Vector3d& p_WC, double pitch_rad = 0.0) {
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = Eigen::Vector3d(0, -1, 0);
  R_WC.col(1) = Eigen::Vector3d(-std::sin(pitch_rad), 0, -std::cos(pitch_rad));
  R_WC.col(2) = Eigen::Vector3d(std::cos(pitch_rad), 0, -std::sin(pitch_rad));
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WC;
  X_WC.translation() = p_WC;
  return X_WC;
}

// A cube face-on across the whole view at depth z_m ahead of a camera at kCentre_W.
DistractorSpec WallAt(double z_m) {
  DistractorSpec wall;
  wall.shape = DistractorSpec::Shape::kBox;
  wall.size_m = 200.0;
  wall.p_W = kCentre_W + Eigen::Vector3d(z_m + 100.0, 0, 0);
  return wall;
}

SceneView Scene(const ArenaSpec& arena) {
  SceneView scene;
  scene.arena = arena;
  return scene;
}

DepthRenderer Renderer(const DepthCameraSpec& spec, std::uint64_t seed = 1) {
  return DepthRenderer(spec, HugeArena(), MakeNoiseSource(seed, "depth"));
}

float At(const DepthRenderer& renderer, int u, int v) {
  return renderer.ideal_depth_m()[static_cast<std::size_t>(v) * renderer.spec().width_px + u];
}

TEST(DepthRenderer, FlatGroundSeenFromAboveMatchesTheClosedForm) {
  // Camera h above the ground, axis theta below the horizon: the ray of normalised (x, y) is
  // d_W = x (0, -1, 0) + y (-sin t, 0, -cos t) + (cos t, 0, -sin t), falling
  // sin t + y cos t per unit depth, so it meets z = 0 at depth z = h / (sin t + y cos t),
  // whatever x.
  const double h_m = 3.0;
  const double theta_rad = 30 * kDeg;
  DepthRenderer renderer = Renderer(Noiseless());
  cv::Mat depth;
  renderer.Render(LookingAlongX({5000, 5000, h_m}, theta_rad), Scene(HugeArena()), -1, depth);
  const perception::CameraIntrinsics k = renderer.camera().intrinsics();
  int checked = 0;
  for (int v = 0; v < k.height_px; ++v) {
    const double y = (v - k.cy_px) / k.fy_px;
    const double fall = std::sin(theta_rad) + y * std::cos(theta_rad);
    for (int u = 0; u < k.width_px; ++u) {
      if (fall <= 0.0) {
        EXPECT_TRUE(std::isinf(At(renderer, u, v))) << "above the horizon: sky";
        continue;
      }
      const double z_m = h_m / fall;
      EXPECT_NEAR(At(renderer, u, v), z_m, 1e-5 * z_m) << u << "," << v;
      // Without noise a valid pixel reads its ideal depth; beyond 10 m it is invalid.
      EXPECT_NEAR(depth.at<float>(v, u), z_m <= 10.0 ? z_m : 0.0, 1e-5 * z_m);
      ++checked;
    }
  }
  EXPECT_GT(checked, k.width_px * k.height_px / 2);
}

TEST(DepthRenderer, SphereOnTheAxisIsSeenAtDistanceLessRadius) {
  const double d_m = 4.0;
  const double r_m = 0.225;
  DepthRenderer renderer = Renderer(Noiseless());
  SceneView scene = Scene(HugeArena());
  SceneView::Balloon balloon;
  balloon.p_WT = kCentre_W + Eigen::Vector3d(d_m, 0, 0);
  balloon.radius_m = r_m;
  balloon.p_W_base = balloon.p_WT - Eigen::Vector3d(0, 0, 2.0);
  balloon.p_W_pole_top = balloon.p_WT;
  scene.balloons.push_back(balloon);
  cv::Mat depth;
  renderer.Render(LookingAlongX(kCentre_W), scene, -1, depth);
  const int u = 105, v = 60;  // on the optical axis
  EXPECT_NEAR(At(renderer, u, v), d_m - r_m, 1e-5);
  EXPECT_NEAR(depth.at<float>(v, u), d_m - r_m, 1e-5);
  // The pole below it, seen at the depth of its near side: d - pole radius.
  const double pole_y = 1.0;  // 1 m below the centre, well clear of the sphere
  const int v_pole = static_cast<int>(
      std::lround(60 + renderer.camera().intrinsics().fy_px * pole_y / (d_m - 0.01)));
  EXPECT_NEAR(At(renderer, u, v_pole), d_m - balloon.pole_radius_m, 2e-3);
  // Beside it: nothing (sky).
  EXPECT_TRUE(std::isinf(At(renderer, 0, v)));
}

// The coverage of a pixel whose footprint (s_along, s_up) is centred on a cord crossing, the
// footprint wider than the cords (t < s): each axis covers t / s, the cords together
// 1 - (1 - t / s_along)(1 - t / s_up).
double CrossingCoverage(double distance_m, const perception::CameraIntrinsics& k, double cord_m) {
  return 1.0 - (1.0 - cord_m * k.fx_px / distance_m) * (1.0 - cord_m * k.fy_px / distance_m);
}

TEST(DepthRenderer, NetAheadIsSeenWhereItsCordsCoverEnoughOfThePixel) {
  ArenaSpec arena = HugeArena();
  arena.length_m = 5008.0;  // the net x = L is 8 m ahead of the camera
  const double distance_m = 8.0;
  // On a cord crossing (multiples of 0.25 m), between two of the 10 m posts.
  const Eigen::Vector3d p_WC(5000.0, 5002.5, 10.0);
  DepthCameraSpec spec = Noiseless();
  spec.edge_fraction = 10.0;  // a see-through mesh makes depth edges everywhere: not tested here
  const perception::CameraIntrinsics k = spec.Intrinsics();
  const double coverage = CrossingCoverage(distance_m, k, arena.net_cord_m);
  ASSERT_GT(coverage, 0.2);
  ASSERT_LT(coverage, 0.4);
  for (const double threshold : {coverage - 0.01, coverage + 0.01}) {
    spec.net_coverage_min = threshold;
    DepthRenderer renderer(spec, arena, MakeNoiseSource(1, "depth"));
    cv::Mat depth;
    renderer.Render(LookingAlongX(p_WC), Scene(arena), -1, depth);
    if (threshold < coverage) {
      EXPECT_NEAR(At(renderer, 105, 60), distance_m, 1e-4) << "cords cover enough: the net";
    } else {
      EXPECT_TRUE(std::isinf(At(renderer, 105, 60))) << "see-through to the sky";
    }
  }
  // Close up the footprint is narrower than a cord: on a cord the net, in a hole the sky.
  spec.net_coverage_min = 0.5;
  arena.length_m = 5001.0;
  DepthRenderer near(spec, arena, MakeNoiseSource(1, "depth"));
  cv::Mat depth;
  near.Render(LookingAlongX(p_WC), Scene(arena), -1, depth);
  EXPECT_NEAR(At(near, 105, 60), 1.0, 1e-5);
  const Eigen::Vector3d in_hole_W = p_WC + Eigen::Vector3d(0, 0.5, 0.5) * arena.net_mesh_m;
  near.Render(LookingAlongX(in_hole_W), Scene(arena), -1, depth);
  EXPECT_TRUE(std::isinf(At(near, 105, 60)));
}

TEST(DepthRenderer, CullingNetsByColumnChangesNoDepth) {
  // given the default arena and cameras near its nets and corners, at any heading, rolled and
  // pitched
  const ArenaSpec arena;
  DepthRenderer culled(DepthCameraSpec{}, arena, MakeNoiseSource(1, "depth"));
  DepthRenderer unculled(DepthCameraSpec{}, arena, MakeNoiseSource(1, "depth"));
  unculled.UseUnculledNets();
  int poses = 0;
  for (const Eigen::Vector3d& p_WC :
       {Eigen::Vector3d(3, 20, 5), Eigen::Vector3d(97, 37, 2), Eigen::Vector3d(50, 1.5, 12),
        Eigen::Vector3d(6, 5, 19), Eigen::Vector3d(90, 20, 0.5)}) {
    for (double yaw_deg = 0; yaw_deg < 360; yaw_deg += 37) {
      for (const double tilt_deg : {-20.0, 0.0, 35.0}) {
        Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
        X_WC.linear() = (Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(tilt_deg * kDeg, Eigen::Vector3d(1, 1, 0).normalized()))
                            .toRotationMatrix() *
                        LookingAlongX({0, 0, 0}).linear();
        X_WC.translation() = p_WC;
        // when each renders the pose
        cv::Mat depth;
        culled.Render(X_WC, Scene(arena), -1, depth);
        unculled.Render(X_WC, Scene(arena), -1, depth);
        // then their depths before measurement are the same
        ASSERT_EQ(culled.ideal_depth_m(), unculled.ideal_depth_m()) << p_WC.transpose();
        ++poses;
      }
    }
  }
  EXPECT_EQ(poses, 150);
}

TEST(DepthRenderer, NoiseSpreadMatchesTheStereoFormula) {
  for (const double z_m : {3.0, 8.0}) {
    DepthCameraSpec spec = Noiseless();
    spec.subpixel_px = 0.08;
    DepthRenderer renderer = Renderer(spec, 7);
    SceneView scene = Scene(HugeArena());
    scene.distractors.push_back(WallAt(z_m));
    cv::Mat depth;
    renderer.Render(LookingAlongX(kCentre_W), scene, -1, depth);
    // sigma_z = z^2 * subpixel / (fx_full * baseline), fx_full = 4 x the image's fx.
    const double fx_full_px = 4.0 * 105.5 / std::tan(0.5 * 87 * kDeg);
    const double sigma_m = z_m * z_m * 0.08 / (fx_full_px * 0.050);
    cv::Scalar mean, stddev;
    cv::meanStdDev(depth, mean, stddev);
    const double n = static_cast<double>(depth.total());
    EXPECT_NEAR(mean[0], z_m, 4.0 * sigma_m / std::sqrt(n));
    EXPECT_NEAR(stddev[0], sigma_m, 0.03 * sigma_m) << "at " << z_m << " m";
    EXPECT_NEAR(spec.NoiseStd_m(z_m), sigma_m, 1e-12);
  }
}

TEST(DepthRenderer, RandomInvalidPixelsAreTheStatedFraction) {
  DepthCameraSpec spec = Noiseless();
  spec.invalid_fraction = 0.2;
  DepthRenderer renderer = Renderer(spec);
  SceneView scene = Scene(HugeArena());
  scene.distractors.push_back(WallAt(5.0));
  cv::Mat depth;
  renderer.Render(LookingAlongX(kCentre_W), scene, -1, depth);
  const double invalid =
      1.0 - static_cast<double>(cv::countNonZero(depth)) / static_cast<double>(depth.total());
  // 25,531 pixels: the binomial's std is 0.25 %.
  EXPECT_NEAR(invalid, 0.2, 0.01);
}

TEST(DepthRenderer, SurfacesNearerThanMinOrBeyondMaxDepthAreInvalid) {
  for (const auto& [z_m, valid] :
       {std::pair{0.2, false}, {0.3, true}, {9.9, true}, {10.5, false}}) {
    DepthRenderer renderer = Renderer(Noiseless());
    SceneView scene = Scene(HugeArena());
    scene.distractors.push_back(WallAt(z_m));
    cv::Mat depth;
    renderer.Render(LookingAlongX(kCentre_W), scene, -1, depth);
    EXPECT_EQ(cv::countNonZero(depth), valid ? static_cast<int>(depth.total()) : 0) << z_m;
  }
}

TEST(DepthRenderer, DepthEdgesAreInvalidOnBothSides) {
  DepthRenderer renderer = Renderer(Noiseless());
  SceneView scene = Scene(HugeArena());
  scene.distractors.push_back(WallAt(8.0));
  DistractorSpec ball;
  ball.p_W = kCentre_W + Eigen::Vector3d(3.0, 0, 0);
  ball.size_m = 1.0;
  scene.distractors.push_back(ball);
  cv::Mat depth;
  renderer.Render(LookingAlongX(kCentre_W), scene, -1, depth);
  const int w = renderer.spec().width_px;
  const int h = renderer.spec().height_px;
  int edges = 0;
  for (int v = 1; v + 1 < h; ++v) {
    for (int u = 1; u + 1 < w; ++u) {
      const float z = At(renderer, u, v);
      bool edge = false;
      for (const auto& [du, dv] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
        edge = edge || std::abs(At(renderer, u + du, v + dv) - z) > std::max(0.05, 0.1 * z);
      }
      if (edge) {
        ++edges;
        EXPECT_EQ(depth.at<float>(v, u), 0.0f) << u << "," << v;
      } else {
        EXPECT_NEAR(depth.at<float>(v, u), z, 1e-5) << u << "," << v;
      }
    }
  }
  // The ball's rim (about 2 pi 19 px) and the wall around it: both sides of the edge.
  EXPECT_GT(edges, 150);
  EXPECT_NEAR(depth.at<float>(60, 105), 2.5f, 1e-5);
}

TEST(DepthRenderer, TheCarryingUavIsNotDrawnOtherUavsAre) {
  SceneView scene = Scene(HugeArena());
  scene.distractors.push_back(WallAt(8.0));
  for (const double ahead_m : {2.0, 4.0}) {
    SceneView::Uav uav;
    uav.X_WB.translation() = kCentre_W + Eigen::Vector3d(ahead_m, 0, 0);
    uav.box_m = Eigen::Vector3d(1.0, 1.0, 1.0);
    scene.uavs.push_back(uav);
  }
  DepthRenderer renderer = Renderer(Noiseless());
  cv::Mat depth;
  renderer.Render(LookingAlongX(kCentre_W), scene, 0, depth);
  EXPECT_NEAR(At(renderer, 105, 60), 3.5f, 1e-5) << "UAV 1's near face, UAV 0 skipped";
  renderer.Render(LookingAlongX(kCentre_W), scene, 1, depth);
  EXPECT_NEAR(At(renderer, 105, 60), 1.5f, 1e-5) << "UAV 0's near face";
}

TEST(DepthRenderer, SameSeedSameImageOtherSeedOtherNoise) {
  DepthCameraSpec spec;
  SceneView scene = Scene(HugeArena());
  scene.distractors.push_back(WallAt(6.0));
  cv::Mat a, b, c;
  Renderer(spec, 3).Render(LookingAlongX(kCentre_W), scene, -1, a);
  Renderer(spec, 3).Render(LookingAlongX(kCentre_W), scene, -1, b);
  Renderer(spec, 4).Render(LookingAlongX(kCentre_W), scene, -1, c);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace talon::sim
