// The camera's latency and lost frames, as World delivers them (sim/world_sensors.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim/world.hpp"
#include "test_scenarios.hpp"

namespace talon::sim {
namespace {

// A small, quick camera: only the schedule matters here.
CameraSpec TinyCamera(double rate_hz, double latency_s, double drop_probability) {
  CameraSpec spec = CameraSpec::Forward().Flawless();
  spec.width_px = 32;
  spec.height_px = 24;
  spec.rate_hz = rate_hz;
  spec.latency_s = latency_s;
  spec.drop_probability = drop_probability;
  return spec;
}

TEST(CameraDelivery, AFrameArrivesItsLatencyAfterTheExposureItIsStampedWith) {
  // given a 30 Hz camera with 40 ms of latency
  Scenario scenario = testing::HoveringUav({20, 20, 5});
  scenario.uavs[0].cameras = {TinyCamera(30.0, 0.04, 0.0)};
  World world(scenario);
  std::vector<double> lag_s;
  std::vector<double> stamp_s;
  // when the world steps and frames are taken as they come
  while (world.time_s() < 1.0) {
    world.Step();
    for (const CameraFrame& frame : world.TakeCameraFrames(0)) {
      lag_s.push_back(world.time_s() - frame.time_s);
      stamp_s.push_back(frame.time_s);
    }
  }
  // then each is stamped with its exposure, k / 30 s, and arrives 40 ms later (to a step)
  ASSERT_EQ(lag_s.size(), 29u);  // exposures 0 .. 28 / 30 s arrive by 1 s
  for (std::size_t k = 0; k < lag_s.size(); ++k) {
    EXPECT_NEAR(stamp_s[k], k / 30.0, world.step_s()) << k;
    EXPECT_NEAR(lag_s[k], 0.04, 0.5 * world.step_s() + 1e-9) << k;
  }
}

TEST(CameraDelivery, FramesAreLostAtTheirStatedRate) {
  // given a 100 Hz camera that loses 10 % of its frames
  Scenario scenario = testing::HoveringUav({20, 20, 5});
  const double p = 0.1;
  scenario.uavs[0].cameras = {TinyCamera(100.0, 0.0, p)};
  World world(scenario);
  // when 2000 frames are exposed
  int delivered = 0;
  while (world.time_s() < 19.995) {
    world.Step();
    delivered += static_cast<int>(world.TakeCameraFrames(0).size());
  }
  // then the lost count is binomial(2000, 0.1): within 4 standard deviations of 200
  const int exposed = 2000;
  const double sigma = std::sqrt(exposed * p * (1.0 - p));
  EXPECT_NEAR(exposed - delivered, exposed * p, 4.0 * sigma);
}

TEST(CameraDelivery, TheSameSeedLosesTheSameFrames) {
  Scenario scenario = testing::HoveringUav({20, 20, 5});
  scenario.uavs[0].cameras = {TinyCamera(100.0, 0.02, 0.3)};
  auto stamps = [](const Scenario& s) {
    World world(s);
    std::vector<double> times;
    while (world.time_s() < 2.0) {
      world.Step();
      for (const CameraFrame& frame : world.TakeCameraFrames(0))
        times.push_back(frame.time_s);
    }
    return times;
  };
  const std::vector<double> a = stamps(scenario);
  EXPECT_EQ(a, stamps(scenario));
  scenario.seed += 1;
  EXPECT_NE(a, stamps(scenario));
}

TEST(CameraDelivery, ACameraThatStopsStreamingDeliversNothingAndLeavesTheOthersAsTheyWere) {
  // given two 30 Hz cameras, lossy, and the frames camera 0 delivers with both streaming
  Scenario scenario = testing::HoveringUav({20, 20, 5});
  scenario.uavs[0].cameras = {TinyCamera(30.0, 0.02, 0.2), TinyCamera(30.0, 0.02, 0.2)};
  scenario.uavs[0].cameras[1].name = "manipulator";
  auto frames = [&](bool second_streams) {
    World world(scenario);
    world.SetCameraStreaming(0, 1, second_streams);
    std::vector<std::pair<int, double>> taken;
    while (world.time_s() < 2.0) {
      world.Step();
      for (const CameraFrame& frame : world.TakeCameraFrames(0))
        taken.emplace_back(frame.camera_index, frame.time_s);
    }
    return taken;
  };
  const auto both = frames(true);
  // when camera 1 stops streaming
  const auto first_only = frames(false);
  // then it delivers nothing, and camera 0 delivers exactly the frames it did
  std::vector<std::pair<int, double>> first_of_both;
  for (const auto& frame : both)
    if (frame.first == 0) first_of_both.push_back(frame);
  EXPECT_LT(first_of_both.size(), both.size());
  EXPECT_EQ(first_only, first_of_both);
  World world(scenario);
  EXPECT_THROW(world.SetCameraStreaming(0, 2, false), std::out_of_range);
}

}  // namespace
}  // namespace talon::sim
