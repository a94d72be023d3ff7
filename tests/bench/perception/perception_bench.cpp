// Perception benchmarks, one core. Run from a Release build:
//   build/release/tests/bench/perception/perception_bench --benchmark_min_time=0.5
// Issue 3 budgets: pipeline with five balloons <= 1 ms at 640x480 and <= 2.5 ms at
// 1280x720; tracker step with 20 tracks and 20 detections <= 20 us.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "perception/cpu/cpu_features.hpp"
#include "perception/detection/class_lookup_avx512.hpp"
#include "perception/detection/colour_and_shape_detector.hpp"
#include "perception/detection/colour_segmenter.hpp"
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

// The detector's first pass: the colour classes of every second pixel of a 640x480 frame of
// noisy colours (red, green and white classes). 0: a pixel at a time (any machine); 1: sixteen
// at a time (AVX-512 VBMI).
void BM_ClassifySubsampled(benchmark::State& state) {
  cv::Mat image(480, 640, CV_8UC3);
  cv::randu(image, cv::Scalar(60, 90, 60), cv::Scalar(200, 220, 200));
  ColourSegmenter segmenter({ColourClassSpec::Preset("red"), ColourClassSpec::Preset("green"),
                             ColourClassSpec::Preset("white")});
  if (state.range(0) == 0) segmenter.UseScalarPath();
  if (state.range(0) == 1 && !HasAvx512Vbmi()) state.SkipWithError("no AVX-512");
  cv::Mat bits;
  for (auto _ : state) {
    segmenter.ClassifySubsampled(image, 2, bits);
    benchmark::DoNotOptimize(bits.data);
  }
}
BENCHMARK(BM_ClassifySubsampled)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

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

// Not timings: the accuracy figures of issue 3, as counters (one iteration each), on the
// same renders as the tests. Relative range error in percent.
double RangeErrorPercent(const PinholeCamera& camera, const Eigen::Vector3d& p_CT,
                         const cv::Vec3d& colour, Background background, std::uint64_t seed,
                         double* naive_error_percent = nullptr) {
  SceneOptions options;
  options.background = background;
  options.seed = seed;
  ColourAndShapeDetector detector(
      ColourAndShapeDetectorParams::ForColours({"red", "green", "white"}));
  const auto detections =
      detector.Detect(testing::RenderScene(camera, {{p_CT, 0.225, colour}}, options));
  const BalloonLocaliser localiser(camera, {});
  const auto estimate =
      detections.size() == 1 ? localiser.LocaliseOutline(detections[0].outline_px) : std::nullopt;
  if (!estimate) return std::nan("");
  if (naive_error_percent) {
    const double size_px = std::max(detections[0].box_px.width, detections[0].box_px.height);
    *naive_error_percent =
        100.0 * ((0.45 * camera.intrinsics().fx_px / size_px) / p_CT.norm() - 1.0);
  }
  return 100.0 * (estimate->range_m / p_CT.norm() - 1.0);
}

void BM_AccuracyRangeAt10m(benchmark::State& state) {
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2));
  double max_abs = 0, sum = 0;
  int n = 0;
  for (auto _ : state) {
    for (double off_deg : {0.0, 15.0, 30.0}) {
      for (Background background : {Background::kSky, Background::kGround}) {
        for (const cv::Vec3d& colour : {testing::kRedBgr, testing::kGreenBgr, testing::kWhiteBgr}) {
          for (int trial = 0; trial < 4; ++trial) {
            const Eigen::Vector3d p_CT = testing::PointOffAxis(
                10.0 + 0.011 * trial, off_deg * kPi / 180, 0.4 + 0.013 * trial);
            const double error = RangeErrorPercent(camera, p_CT, colour, background, trial + 1);
            max_abs = std::max(max_abs, std::abs(error));
            sum += error;
            ++n;
          }
        }
      }
    }
  }
  state.counters["max_abs_error_pct"] = max_abs;
  state.counters["mean_error_pct"] = sum / n;
  state.counters["cases"] = n;
}
BENCHMARK(BM_AccuracyRangeAt10m)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_AccuracyBiasAt45deg(benchmark::State& state) {
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2));
  for (auto _ : state) {
    for (double range_m : {5.0, 10.0, 15.0}) {
      double sum = 0, naive_sum = 0;
      const int trials = 8;
      for (int trial = 0; trial < trials; ++trial) {
        const Eigen::Vector3d p_CT = testing::PointOffAxis(range_m + 0.017 * trial, 45 * kPi / 180,
                                                           std::atan2(3.0, 4.0) + 0.004 * trial);
        double naive = 0;
        sum += RangeErrorPercent(camera, p_CT, testing::kRedBgr, Background::kSky, 100 + trial,
                                 &naive);
        naive_sum += naive;
      }
      const std::string at = std::to_string(static_cast<int>(range_m)) + "m";
      state.counters["bias_pct_" + at] = sum / trials;
      state.counters["naive_bias_pct_" + at] = naive_sum / trials;
    }
  }
}
BENCHMARK(BM_AccuracyBiasAt45deg)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace talon::perception
