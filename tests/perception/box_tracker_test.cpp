#include "perception/tracking/box_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>

#include "perception/detection/colour_and_shape_detector.hpp"
#include "perception/metrics/mot_metrics.hpp"
#include "sphere_scene.hpp"

namespace talon::perception {
namespace {

using testing::kRedBgr;
using testing::RenderScene;
using testing::SceneBalloon;
using testing::SceneOptions;

constexpr double kPi = std::numbers::pi;

Detection BoxAt(double cx, double cy, double size = 14.0, int class_id = 0) {
  Detection detection;
  detection.box_px = cv::Rect2d(cx - 0.5 * size, cy - 0.5 * size, size, size);
  detection.class_id = class_id;
  detection.score = 0.9;
  return detection;
}

double CentreX(const cv::Rect2d& box) {
  return box.x + 0.5 * box.width;
}

TEST(BoxKalmanFilter, BlockFormEqualsDense8x8Filter) {
  // given the same noise, a dense 8x8 constant-velocity filter as the reference
  const BoxKalmanParams params;
  const Eigen::Vector4d z0(100, 50, 20, 22);
  BoxKalmanFilter filter(z0, params);
  using Matrix8 = Eigen::Matrix<double, 8, 8>;
  Eigen::Matrix<double, 8, 1> x = Eigen::Matrix<double, 8, 1>::Zero();
  x.head<4>() = z0;
  Matrix8 p = filter.covariance();
  Eigen::Matrix<double, 4, 8> h = Eigen::Matrix<double, 4, 8>::Zero();
  h.leftCols<4>().setIdentity();
  Eigen::Vector4d r_diag(params.centre_measurement_std_px, params.centre_measurement_std_px,
                         params.size_measurement_std_px, params.size_measurement_std_px);
  const Eigen::Matrix4d r = r_diag.cwiseAbs2().asDiagonal();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0, 2);
  for (int step = 0; step < 15; ++step) {
    const double dt = 0.05 + 0.01 * step;
    Matrix8 f = Matrix8::Identity();
    f.topRightCorner<4, 4>() = dt * Eigen::Matrix4d::Identity();
    Matrix8 q = Matrix8::Zero();
    for (int i = 0; i < 4; ++i) {
      const double a = i < 2 ? params.centre_accel_std_px_s2 : params.size_accel_std_px_s2;
      q(i, i) = a * a * std::pow(dt, 4) / 4;
      q(i, i + 4) = q(i + 4, i) = a * a * std::pow(dt, 3) / 2;
      q(i + 4, i + 4) = a * a * dt * dt;
    }
    x = f * x;
    p = f * p * f.transpose() + q;
    filter.Predict(dt);
    const Eigen::Vector4d z(100 + 30 * step * dt + noise(rng), 50 - 10 * step * dt + noise(rng),
                            20 + noise(rng), 22 + noise(rng));
    const Eigen::Matrix4d s = h * p * h.transpose() + r;
    const Eigen::Matrix<double, 8, 4> k = p * h.transpose() * s.inverse();
    x += k * (z - h * x);
    p = (Matrix8::Identity() - k * h) * p;
    filter.Update(z);
    // then both agree to rounding
    EXPECT_LT((filter.state() - x).norm(), 1e-9 * (1 + x.norm())) << "step " << step;
    EXPECT_LT((filter.covariance() - p).norm(), 1e-9 * (1 + p.norm())) << "step " << step;
  }
}

TEST(BoxTracker, KeepsOneIdThroughThirtyFramesOfSwayWithTwentyPercentMissing) {
  // given a balloon swaying on its pole, 6 m away, seen at 10 Hz, and a detector that
  // misses a fifth of the frames
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2));
  ColourAndShapeDetector detector(ColourAndShapeDetectorParams::ForColours({"red"}));
  BoxTracker tracker(BoxTrackerParams{});
  std::mt19937_64 rng(42);
  std::bernoulli_distribution missed(0.2);
  const double dt_s = 0.1;
  std::set<std::int64_t> ids_seen;
  int missed_frames = 0;
  for (int frame = 0; frame < 30; ++frame) {
    const double t = frame * dt_s;
    const double sway_m = 0.6 * std::sin(2 * kPi * 0.5 * t);
    const Eigen::Vector3d p_CT(0.5 + sway_m, -0.3 + 0.1 * sway_m * sway_m, 6.0 + 0.2 * sway_m);
    SceneOptions options;
    options.seed = frame + 1;
    std::vector<Detection> detections =
        detector.Detect(RenderScene(camera, {{p_CT, 0.225, kRedBgr}}, options));
    ASSERT_EQ(detections.size(), 1u) << "frame " << frame;
    if (frame > 0 && missed(rng)) {
      detections.clear();
      ++missed_frames;
    }
    // when tracked
    const auto& tracks = tracker.Step(detections, dt_s);
    // then there is one track, always the same
    ASSERT_EQ(tracks.size(), 1u) << "frame " << frame;
    ids_seen.insert(tracks[0].id);
    if (frame >= 5) {
      EXPECT_TRUE(tracks[0].confirmed) << "frame " << frame;
    }
  }
  EXPECT_GE(missed_frames, 4);  // the seed really drops about a fifth
  EXPECT_EQ(ids_seen.size(), 1u);
}

// Two balloons 10 m away on crossing diagonal paths, centres passing 0.55 m (about 1.2
// diameters) apart, seen at 1 / dt_s Hz; returns the number of id switches.
int IdSwitchesOfCrossingBalloons(const BoxTrackerParams& params, double dt_s) {
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2));
  ColourAndShapeDetector detector(ColourAndShapeDetectorParams::ForColours({"red"}));
  BoxTracker tracker(params);
  std::map<std::int64_t, int> balloon_of_id;
  int switches = 0;
  for (int frame = 0; frame * dt_s <= 2.6; ++frame) {
    const double t = frame * dt_s;
    // Relative path (-4 + 3t, t - 1.2 - offset) passes |3 offset - 0.4| / sqrt(10) = 0.55 m
    // from the origin for offset = -0.446.
    const std::vector<Eigen::Vector3d> p_CT = {{-2.0 + 1.5 * t, -0.6 + 0.5 * t, 10.0},
                                               {2.0 - 1.5 * t, 0.154 - 0.5 * t, 10.0}};
    SceneOptions options;
    options.seed = 7 * frame + 1;
    const cv::Mat image =
        RenderScene(camera, {{p_CT[0], 0.225, kRedBgr}, {p_CT[1], 0.225, kRedBgr}}, options);
    const auto detections = detector.Detect(image);
    EXPECT_EQ(detections.size(), 2u) << "frame " << frame;
    for (const BoxTrack& track : tracker.Step(detections, dt_s)) {
      if (track.detection_index < 0) continue;
      const Eigen::Vector2d centre(track.box_px.x + 0.5 * track.box_px.width,
                                   track.box_px.y + 0.5 * track.box_px.height);
      const double d0 = (*camera.ProjectToPixel(p_CT[0]) - centre).norm();
      const double d1 = (*camera.ProjectToPixel(p_CT[1]) - centre).norm();
      const int balloon = d0 < d1 ? 0 : 1;
      const auto [it, inserted] = balloon_of_id.emplace(track.id, balloon);
      if (it->second != balloon) {
        ++switches;
        it->second = balloon;
      }
    }
  }
  return switches;
}

TEST(BoxTracker, NoIdSwitchWhenTwoBalloonsPassClose) {
  EXPECT_EQ(IdSwitchesOfCrossingBalloons(BoxTrackerParams{}, 0.25), 0);
}

TEST(BoxTracker, CrossingTestCatchesATrackerWithoutVelocity) {
  // The same scene, tracked by nearest previous position only (rates pinned near zero):
  // the boxes move further per frame than they are apart, so ids swap. This shows the
  // test above can fail.
  BoxTrackerParams params;
  params.kalman.initial_rate_std_px_s = 1e-3;
  params.kalman.centre_accel_std_px_s2 = 1e-3;
  params.kalman.centre_measurement_std_px = 1e-3;
  EXPECT_GT(IdSwitchesOfCrossingBalloons(params, 0.25), 0);
}

TEST(BoxTracker, ScoresPerfectMotMetricsOnSwayingBalloonsFromRenderedFrames) {
  // given three balloons swaying out of phase, 6 to 12 m away, rendered at 10 Hz
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2));
  ColourAndShapeDetector detector(ColourAndShapeDetectorParams::ForColours({"red"}));
  BoxTracker tracker(BoxTrackerParams{});
  std::vector<MotFrame> frames;
  for (int frame = 0; frame < 30; ++frame) {
    const double t = 0.1 * frame;
    std::vector<SceneBalloon> scene;
    MotFrame mot;
    for (int i = 0; i < 3; ++i) {
      const double sway_m = 0.5 * std::sin(2 * kPi * 0.4 * t + 2.0 * i);
      const Eigen::Vector3d p_CT(-2.0 + 2.0 * i + sway_m, 0.3 * (i - 1), 6.0 + 3.0 * i);
      scene.push_back({p_CT, 0.225, kRedBgr});
      mot.truth.push_back({i, testing::TrueSphereBox(camera, p_CT, 0.225), 0});
    }
    SceneOptions options;
    options.seed = frame + 1;
    // when tracked, reporting confirmed tracks only
    for (const BoxTrack& track :
         tracker.Step(detector.Detect(RenderScene(camera, scene, options)), 0.1)) {
      if (track.confirmed) mot.hypotheses.push_back({track.id, track.box_px, 0});
    }
    frames.push_back(std::move(mot));
  }
  const MotMetrics metrics = EvaluateMot(frames);
  // then only the first two frames (before confirmation) are missed, and ids never switch
  EXPECT_EQ(metrics.id_switches, 0);
  EXPECT_EQ(metrics.false_positives, 0);
  EXPECT_EQ(metrics.misses, 2 * 3);
  EXPECT_GE(metrics.mota, 0.93);
  EXPECT_GE(metrics.idf1, 0.96);
  EXPECT_GE(metrics.motp, 0.8);
}

TEST(BoxTracker, ConfirmsAfterMinHitsConsecutiveMatchesAndDeletesAfterMaxAge) {
  BoxTrackerParams params;
  params.min_hits = 3;
  params.max_age = 2;
  BoxTracker tracker(params);
  // Frames 1-2: seen, not yet confirmed; frame 3: confirmed.
  EXPECT_FALSE(tracker.Step({BoxAt(100, 100)}, 0.1)[0].confirmed);
  EXPECT_FALSE(tracker.Step({BoxAt(101, 100)}, 0.1)[0].confirmed);
  EXPECT_TRUE(tracker.Step({BoxAt(102, 100)}, 0.1)[0].confirmed);
  // Misses 1 and 2 coast on the predicted velocity; miss 3 deletes.
  const double before = CentreX(tracker.tracks()[0].box_px);
  ASSERT_EQ(tracker.Step({}, 0.1).size(), 1u);
  EXPECT_GT(CentreX(tracker.tracks()[0].box_px), before);
  EXPECT_EQ(tracker.tracks()[0].detection_index, -1);
  ASSERT_EQ(tracker.Step({}, 0.1).size(), 1u);
  EXPECT_TRUE(tracker.Step({}, 0.1).empty());
}

TEST(BoxTracker, ConfirmationNeedsConsecutiveHits) {
  BoxTrackerParams params;
  params.min_hits = 3;
  BoxTracker tracker(params);
  tracker.Step({BoxAt(100, 100)}, 0.1);
  tracker.Step({BoxAt(100, 100)}, 0.1);
  tracker.Step({}, 0.1);
  tracker.Step({BoxAt(100, 100)}, 0.1);
  EXPECT_FALSE(tracker.tracks()[0].confirmed);
  tracker.Step({BoxAt(100, 100)}, 0.1);
  EXPECT_FALSE(tracker.tracks()[0].confirmed);
  tracker.Step({BoxAt(100, 100)}, 0.1);
  EXPECT_TRUE(tracker.tracks()[0].confirmed);
  EXPECT_EQ(tracker.tracks()[0].hits, 5);
}

TEST(BoxTracker, GatedOrOtherClassDetectionsStartNewTracksWithUniqueIds) {
  BoxTrackerParams params;
  params.gate_px = 20;
  params.gate_size_factor = 0;
  params.gate_sigmas = 0;
  BoxTracker tracker(params);
  tracker.Step({BoxAt(100, 100)}, 0.1);
  // 50 px away: beyond the gate. Same place, other class: not a match either.
  const auto& tracks = tracker.Step({BoxAt(150, 100), BoxAt(100, 100, 14, 1)}, 0.1);
  ASSERT_EQ(tracks.size(), 3u);
  EXPECT_EQ(tracks[0].detection_index, -1);
  std::set<std::int64_t> ids;
  for (const auto& track : tracks)
    ids.insert(track.id);
  EXPECT_EQ(ids.size(), 3u);
}

TEST(BoxTracker, RejectsBadParametersAndTimeSteps) {
  BoxTrackerParams params;
  params.min_hits = 0;
  EXPECT_THROW(BoxTracker{params}, std::invalid_argument);
  params = {};
  params.gate_px = -1;
  EXPECT_THROW(BoxTracker{params}, std::invalid_argument);
  params = {};
  params.kalman.centre_measurement_std_px = 0;
  EXPECT_THROW(BoxTracker{params}, std::invalid_argument);
  BoxTracker tracker(BoxTrackerParams{});
  EXPECT_THROW(tracker.Step({}, -0.1), std::invalid_argument);
  EXPECT_THROW(tracker.Step({}, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace talon::perception
