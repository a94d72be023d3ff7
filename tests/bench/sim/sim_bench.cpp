// Real-time factors of the simulator on one core. Run from a Release build:
//   build/sim/tests/bench/sim/sim_bench --benchmark_min_time=2
// The counter "realtime_x" is simulated seconds per second of this thread's CPU time: the
// one-core figure, unaffected by other processes sharing the machine. OpenCV runs on this
// thread alone (cv::setNumThreads(1)) so none of the work escapes the clock.
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "sim/convex_fill.hpp"
#include "sim/lens_distortion.hpp"
#include "sim/level_blend.hpp"
#include "sim/scenario_loader.hpp"
#include "sim/seeding.hpp"
#include "sim/sensor_noise.hpp"
#include "sim/state_estimator.hpp"
#include "sim/world.hpp"

namespace talon::sim {
namespace {

const std::string kDefault = std::string(TALON_SOURCE_DIR) + "/sim/scenarios/mbzirc2020.xml";
constexpr double kChunk_s = 10.0;

// The default scenario (five balloons, 3 m/s gusty wind) with `uavs` UAVs airborne at 5 m,
// 15 m apart along the arena.
Scenario Airborne(int uavs, bool forward_camera_only) {
  Scenario scenario = LoadScenario(kDefault, 1);
  UavSpec uav = scenario.uavs.front();
  uav.p_WB.z() = 5.0;
  if (forward_camera_only) {
    uav.cameras.resize(1);
    uav.depth.enabled = false;
  }
  scenario.uavs.clear();
  for (int k = 0; k < uavs; ++k) {
    uav.name = "uav" + std::to_string(k + 1);
    uav.p_WB.x() = 15.0 + 15.0 * k;
    uav.p_WB.y() = 20.0;
    scenario.uavs.push_back(uav);
  }
  return scenario;
}

// Flies every UAV in a 5 m circle (2 m/s forward, 0.4 rad/s yaw), draining colour and depth
// frames like a Platform would. A crash would change what is measured, so it is an error.
void Fly(benchmark::State& state, const Scenario& scenario, bool sensors) {
  cv::setNumThreads(1);
  World world(scenario);
  world.SetSensorsEnabled(sensors);
  VelocityCommand command;
  command.v = Eigen::Vector3d(2.0, 0.0, 0.0);
  command.frame = CommandFrame::kBody;
  command.yaw_rate_rad_s = 0.4;
  for (int k = 0; k < world.uav_count(); ++k)
    world.SetCommand(k, command);
  double simulated_s = 0.0;
  std::int64_t frames = 0;
  for (auto _ : state) {
    const double start_s = world.time_s();
    while (world.time_s() - start_s < kChunk_s) {
      world.Step();
      for (int k = 0; k < world.uav_count(); ++k) {
        frames += static_cast<std::int64_t>(world.TakeCameraFrames(k).size());
        benchmark::DoNotOptimize(world.TakeDepthFrames(k));
      }
    }
    simulated_s += world.time_s() - start_s;
  }
  if (!world.events().empty()) state.SkipWithError("a UAV crashed or popped a balloon");
  state.counters["realtime_x"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["frames_per_sim_s"] = static_cast<double>(frames) / simulated_s;
  cv::setNumThreads(-1);
}

void BM_Physics_OneUavFiveBalloons(benchmark::State& state) {
  Fly(state, Airborne(1, true), false);
}
BENCHMARK(BM_Physics_OneUavFiveBalloons)->Unit(benchmark::kMillisecond);

void BM_PhysicsAndForwardCamera30Hz(benchmark::State& state) {
  Fly(state, Airborne(1, true), true);
}
BENCHMARK(BM_PhysicsAndForwardCamera30Hz)->Unit(benchmark::kMillisecond);

// Both cameras (640x480 at 30 Hz and 320x240 at 15 Hz) and the depth camera (212x120, 15 Hz).
void BM_PhysicsAndAllSensors(benchmark::State& state) {
  Fly(state, Airborne(1, false), true);
}
BENCHMARK(BM_PhysicsAndAllSensors)->Unit(benchmark::kMillisecond);

void BM_Physics_FiveUavsFiveBalloons(benchmark::State& state) {
  Fly(state, Airborne(5, true), false);
}
BENCHMARK(BM_Physics_FiveUavsFiveBalloons)->Unit(benchmark::kMillisecond);

// One 640x480 forward frame, per frame, on one core (OpenCV's worker threads would hide
// their CPU time from this thread's clock). `flaws` 0: the flawless camera (the scene alone);
// 1: the default camera (lens, noise, exposure; hovering, so no blur); 2: the default camera
// turning at 1 rad/s, so motion blur too; 3: as 1 at 320x240, what a budget of 20 ms of CPU
// per simulated second could afford at 30 Hz.
void BM_RenderForwardFrame(benchmark::State& state) {
  cv::setNumThreads(1);
  Scenario scenario = Airborne(1, true);
  CameraSpec& camera = scenario.uavs[0].cameras[0];
  if (state.range(0) == 0) camera = camera.Flawless();
  if (state.range(0) == 3) {
    camera.width_px = 320;
    camera.height_px = 240;
  }
  World world(scenario);
  if (state.range(0) == 2) {
    VelocityCommand turn;
    turn.yaw_rate_rad_s = 1.0;
    world.SetCommand(0, turn);
  }
  world.StepFor(1.0);
  for (auto _ : state)
    benchmark::DoNotOptimize(world.RenderCamera(0, 0));
  cv::setNumThreads(-1);
}
BENCHMARK(BM_RenderForwardFrame)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// The default camera's sensor noise on one 640x480 frame, at gain 2, applied over and over
// to the same image (its levels wander; the cost does not depend on them).
void BM_SensorNoise(benchmark::State& state) {
  const CameraSpec camera;
  SensorNoise noise(camera.read_noise_std, camera.electrons_per_level, 640, 480,
                    std::mt19937_64(1));
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar::all(128));
  for (auto _ : state) {
    noise.Apply(2.0, image);
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK(BM_SensorNoise)->Unit(benchmark::kMicrosecond);

// The default lens's distortion of one ideal image into a 640x480 frame: 0 copying runs of
// pixels (any machine), 1 by byte permutes (ByteGather, where the machine has AVX-512 VBMI).
void BM_LensDistortion(benchmark::State& state) {
  const CameraSpec spec;
  perception::CameraIntrinsics k =
      perception::CameraIntrinsics::FromHorizontalFov(spec.width_px, spec.height_px, spec.hfov_rad);
  k.distortion = spec.distortion;
  LensDistortion lens{perception::PinholeCamera(k)};
  if (state.range(0) == 0) lens.UseRunsPath();
  if (state.range(0) == 1 && !ByteGather::Supported()) state.SkipWithError("no AVX-512 VBMI");
  const perception::CameraIntrinsics& ideal = lens.ideal().intrinsics();
  cv::Mat ideal_image(ideal.height_px, ideal.width_px, CV_8UC3);
  cv::randu(ideal_image, cv::Scalar::all(0), cv::Scalar::all(256));
  cv::Mat image;
  for (auto _ : state) {
    lens.Apply(ideal_image, image);
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK(BM_LensDistortion)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

// The renderer's polygon fills on the default lens's 732x551 ideal image: 0 the ground, a
// quadrilateral over the image's lower 55 %; 1 two hundred pentagons of 2 to 20 px (ground
// cells and far patches); 2 the nets' see-through blend over the ground's quadrilateral.
void BM_FillConvexPolygon(benchmark::State& state) {
  cv::Mat image(551, 732, CV_8UC3, cv::Scalar::all(0));
  const std::vector<Eigen::Vector2d> ground = {
      {-1.5, 246.7}, {733.5, 251.2}, {733.5, 552.5}, {-1.5, 552.5}};
  std::vector<std::vector<Eigen::Vector2d>> pentagons;
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d centre(10 + 700 * unit(random), 250 + 290 * unit(random));
    const double radius_px = 1.0 + 9.0 * unit(random);
    std::vector<Eigen::Vector2d> pentagon;
    for (int k = 0; k < 5; ++k) {
      const double a = 1.2566370614359172 * (k + 0.3 * unit(random));
      pentagon.push_back(centre + radius_px * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    pentagons.push_back(pentagon);
  }
  for (auto _ : state) {
    if (state.range(0) == 0) FillConvexPolygon(image, ground, cv::Scalar(120, 110, 80));
    if (state.range(0) == 1) {
      for (const auto& pentagon : pentagons)
        FillConvexPolygon(image, pentagon, cv::Scalar(100, 90, 70));
    }
    if (state.range(0) == 2) BlendConvexPolygon(image, ground, 40, 30);
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK(BM_FillConvexPolygon)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

// The navigation (IMU and GNSS sampling, the filter, the history, publishing) of one UAV
// over one simulated second at the default scenario's 2 ms step, on a steady climb: its cost
// is the time per iteration.
void BM_NavigationPerSimulatedSecond(benchmark::State& state) {
  const Scenario scenario = LoadScenario(kDefault, 1);
  StateEstimator estimator(scenario.uavs.front().estimator, MakeNoiseSource(1, "gnss"),
                           MakeNoiseSource(1, "imu"));
  MultirotorState truth;
  truth.v_WB = Eigen::Vector3d(0.0, 0.0, 1.0);
  const double step_s = scenario.step_s;
  std::int64_t n = 0;
  for (auto _ : state) {
    for (int k = 0; k < static_cast<int>(std::lround(1.0 / step_s)); ++k, ++n) {
      truth.p_WB.z() = 1.0 + truth.v_WB.z() * static_cast<double>(n) * step_s;
      estimator.Update(truth, static_cast<double>(n) * step_s);
    }
    benchmark::DoNotOptimize(estimator.estimate());
  }
}
BENCHMARK(BM_NavigationPerSimulatedSecond)->Unit(benchmark::kMicrosecond);

// One depth frame (212x120, ray cast, stereo noise) of the default scenario from 5 m up at the
// arena's west end, looking along it: ground, nets, poles and balloons in view. The budget is
// 0.3 ms a frame (15 frames a simulated second within 20 ms of CPU for everything).
void BM_RenderDepthFrame(benchmark::State& state) {
  World world(Airborne(1, false));
  world.StepFor(1.0);
  for (auto _ : state)
    benchmark::DoNotOptimize(world.RenderDepth(0));
}
BENCHMARK(BM_RenderDepthFrame)->Unit(benchmark::kMicrosecond);

// The same 3 m from the east net, facing it: the nets' cords are cast at most pixels.
void BM_RenderDepthFrameFacingANet(benchmark::State& state) {
  Scenario scenario = Airborne(1, false);
  scenario.uavs.front().p_WB.x() = 97.0;
  World world(scenario);
  world.StepFor(1.0);
  for (auto _ : state)
    benchmark::DoNotOptimize(world.RenderDepth(0));
}
BENCHMARK(BM_RenderDepthFrameFacingANet)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace talon::sim
