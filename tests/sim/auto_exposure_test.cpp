#include "sim/auto_exposure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/camera_renderer.hpp"
#include "sim/seeding.hpp"

namespace talon::sim {
namespace {

// A scene of one brightness: at the reference exposure it records `radiance` levels, and a
// frame's mean is that scaled by the exposure, saturating at 255.
double MeanOf(const AutoExposure& ae, double radiance) {
  return std::min(255.0, radiance * ae.RadianceScale());
}

TEST(AutoExposure, ConvergesTowardsTheTargetWithItsTimeConstant) {
  // given a 30 Hz camera, target 110, time constant 0.3 s, in a scene twice too bright
  CameraSpec spec = CameraSpec::Forward();
  spec.rate_hz = 30.0;
  AutoExposure ae(spec);
  const double radiance = 220.0;
  const double error0 = std::log(MeanOf(ae, radiance) / spec.exposure_target);
  // when it runs for one time constant (9 frames of 1/30 s)
  for (int k = 0; k < 9; ++k)
    ae.Update(k / 30.0, MeanOf(ae, radiance));
  // then the log error has fallen by e (the first frame's step counts one period too)
  const double error = std::log(MeanOf(ae, radiance) / spec.exposure_target);
  EXPECT_NEAR(error / error0, std::exp(-9.0 / 30.0 / spec.exposure_time_constant_s), 1e-9);
  EXPECT_NEAR(error / error0, std::exp(-1.0), 1e-9);
  // and after many it sits on the target, at gain 1, with a shorter exposure
  for (int k = 9; k < 200; ++k)
    ae.Update(k / 30.0, MeanOf(ae, radiance));
  EXPECT_NEAR(MeanOf(ae, radiance), spec.exposure_target, 1e-6);
  EXPECT_NEAR(ae.exposure_s(), spec.reference_exposure_s * spec.exposure_target / radiance, 1e-9);
  EXPECT_EQ(ae.gain(), 1.0);
}

TEST(AutoExposure, DarknessUsesTheLongestExposureThenGain) {
  CameraSpec spec = CameraSpec::Forward();
  AutoExposure ae(spec);
  for (int k = 0; k < 300; ++k)
    ae.Update(k / 30.0, MeanOf(ae, 2.0));
  EXPECT_EQ(ae.exposure_s(), spec.exposure_max_s);
  EXPECT_EQ(ae.gain(), spec.gain_max);
}

TEST(AutoExposure, OffKeepsTheGivenExposure) {
  CameraSpec spec = CameraSpec::Forward();
  spec.auto_exposure = false;
  spec.exposure_s = 0.007;
  AutoExposure ae(spec);
  for (int k = 0; k < 30; ++k)
    ae.Update(k / 30.0, 250.0);
  EXPECT_EQ(ae.exposure_s(), 0.007);
  EXPECT_EQ(ae.gain(), 1.0);
}

// The exposure the forward camera settles on after 3 s of frames of a scene.
double SettledExposure_s(const LightingSpec& lighting) {
  CameraSpec spec = CameraSpec::Forward();
  ArenaSpec arena;
  CameraRenderer renderer(spec, arena, 1, MakeNoiseSource(1, "camera"));
  SceneView scene;
  scene.arena = arena;
  scene.lighting = lighting;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = -Eigen::Vector3d::UnitY();
  X_WC.linear().col(1) = -Eigen::Vector3d::UnitZ();
  X_WC.linear().col(2) = Eigen::Vector3d::UnitX();
  X_WC.translation() = Eigen::Vector3d(20, 20, 5);
  cv::Mat image;
  for (int k = 0; k < 90; ++k)
    renderer.Render(X_WC, scene, -1, {}, k / 30.0, image);
  EXPECT_NEAR(cv::mean(image.reshape(1))[0], spec.exposure_target, 3.0);
  return renderer.last_exposure_s();
}

TEST(AutoExposure, BrighterSunAndSkyShortenTheExposure) {
  LightingSpec dull;
  dull.sun_intensity = 0.4;
  dull.ambient = 0.2;
  dull.sky_zenith = {70, 90, 120};
  dull.sky_horizon = {120, 125, 130};
  const LightingSpec bright;
  EXPECT_LT(SettledExposure_s(bright), 0.7 * SettledExposure_s(dull));
}

}  // namespace
}  // namespace talon::sim
