// Perception benchmarks, one core. Run from a Release build:
//   build/release/tests/bench/perception/perception_bench --benchmark_min_time=0.5
// Issue 3 budgets: pipeline with five balloons <= 1 ms at 640x480 and <= 2.5 ms at
// 1280x720; tracker step with 20 tracks and 20 detections <= 20 us.
#include <benchmark/benchmark.h>

#include <numbers>
#include <random>

#include "perception/detection/colour_and_shape_detector.hpp"
#include "perception/localisation/balloon_localiser.hpp"
#include "perception/pipeline/balloon_pipeline.hpp"
#include "perception/tracking/box_tracker.hpp"
#include "perception/tracking/hungarian_solver.hpp"
#include "sphere_scene.hpp"

namespace talon::perception {
namespace {

using testing::Background;
using testing::SceneBalloon;
using testing::SceneOptions;

constexpr double kPi = std::numbers::pi;

// Five balloons of the three colours between 5 and 14 m, over a sky-and-ground scene.
cv::Mat FiveBalloonScene(const PinholeCamera& camera) {
  const std::vector<SceneBalloon> balloons = {{{-4, -0.5, 12}, 0.225, testing::kRedBgr},
                                              {{-1, 0.4, 7}, 0.225, testing::kGreenBgr},
                                              {{2, -1.0, 9}, 0.225, testing::kWhiteBgr},
                                              {{4, 0.8, 14}, 0.225, testing::kRedBgr},
                                              {{0.5, 1.5, 5}, 0.225, testing::kWhiteBgr}};
  SceneOptions options;
  options.background = Background::kHorizon;
  options.horizon_row_px = camera.intrinsics().cy_px;
  return testing::RenderScene(camera, balloons, options);
}

Eigen::Isometry3d LevelCameraAlongX() {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  X_WC.linear().col(1) = Eigen::Vector3d(0, 0, -1);
  X_WC.linear().col(2) = Eigen::Vector3d(1, 0, 0);
  return X_WC;
}

void BM_Pipeline(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const int height = static_cast<int>(state.range(1));
  const CameraIntrinsics intrinsics = CameraIntrinsics::FromHorizontalFov(width, height, kPi / 2);
  const PinholeCamera camera(intrinsics);
  const cv::Mat image = FiveBalloonScene(camera);
  BalloonPipeline pipeline(intrinsics, BalloonPipelineParams{});
  const Eigen::Isometry3d X_WC = LevelCameraAlongX();
  std::size_t balloons = 0;
  for (auto _ : state) {
    balloons = pipeline.Process(image, 1.0 / 30, X_WC).size();
    benchmark::DoNotOptimize(balloons);
  }
  if (balloons != 5) state.SkipWithError("pipeline did not find the five balloons");
  state.counters["balloons"] = static_cast<double>(balloons);
}
BENCHMARK(BM_Pipeline)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMicrosecond);

void BM_Detect(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const int height = static_cast<int>(state.range(1));
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(width, height, kPi / 2));
  const cv::Mat image = FiveBalloonScene(camera);
  ColourAndShapeDetector detector(
      ColourAndShapeDetectorParams::ForColours({"red", "green", "white"}));
  for (auto _ : state)
    benchmark::DoNotOptimize(detector.Detect(image));
}
BENCHMARK(BM_Detect)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMicrosecond);

void BM_TrackerStep20x20(benchmark::State& state) {
  // 20 balloons on a grid drifting slowly, so every step matches all 20.
  std::vector<Detection> detections(20);
  BoxTracker tracker(BoxTrackerParams{});
  auto place = [&](int step) {
    for (int i = 0; i < 20; ++i) {
      const double cx = 40 + 60 * (i % 5) + 0.5 * (step % 7);
      const double cy = 40 + 60 * (i / 5) + 0.3 * (step % 5);
      detections[i].box_px = cv::Rect2d(cx - 8, cy - 8, 16, 16);
    }
  };
  for (int step = 0; step < 5; ++step) {
    place(step);
    tracker.Step(detections, 1.0 / 30);
  }
  int step = 5;
  for (auto _ : state) {
    state.PauseTiming();
    place(step++);
    state.ResumeTiming();
    benchmark::DoNotOptimize(tracker.Step(detections, 1.0 / 30).size());
  }
  if (tracker.tracks().size() != 20) state.SkipWithError("tracker lost tracks");
}
BENCHMARK(BM_TrackerStep20x20)->Unit(benchmark::kMicrosecond);

void BM_Hungarian(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> value(0, 100);
  Eigen::MatrixXd cost(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c)
      cost(r, c) = value(rng);
  }
  for (auto _ : state)
    benchmark::DoNotOptimize(SolveAssignment(cost).total_cost);
}
BENCHMARK(BM_Hungarian)->Arg(5)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);

void BM_LocaliseOutline(benchmark::State& state) {
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2));
  const cv::Mat image = FiveBalloonScene(camera);
  ColourAndShapeDetector detector(ColourAndShapeDetectorParams::ForColours({"red"}));
  const auto detections = detector.Detect(image);
  if (detections.empty()) {
    state.SkipWithError("no detection");
    return;
  }
  const BalloonLocaliser localiser(camera, {});
  for (auto _ : state)
    benchmark::DoNotOptimize(localiser.LocaliseOutline(detections[0].outline_px));
  state.counters["outline_points"] = static_cast<double>(detections[0].outline_px.size());
}
BENCHMARK(BM_LocaliseOutline)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace talon::perception
