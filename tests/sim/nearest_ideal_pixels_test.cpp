#include "sim/nearest_ideal_pixels.hpp"

#include <gtest/gtest.h>

#include "sim/camera_spec.hpp"
#include "sim/lens_distortion.hpp"

namespace talon::sim {
namespace {

perception::PinholeCamera Lens(const CameraSpec& spec,
                               const perception::RadialTangentialDistortion& distortion) {
  perception::CameraIntrinsics k =
      perception::CameraIntrinsics::FromHorizontalFov(spec.width_px, spec.height_px, spec.hfov_rad);
  k.distortion = distortion;
  return perception::PinholeCamera(k);
}

TEST(NearestIdealPixels, IsThePixelToNormalisedMapForShippedAndStrongerLenses) {
  // given the shipped cameras' lens, a stronger barrel with decentring, and a pincushion
  const perception::RadialTangentialDistortion shipped = CameraSpec{}.distortion;
  const perception::RadialTangentialDistortion strong{
      .k1 = -0.2, .k2 = 0.04, .p1 = -0.002, .p2 = 0.001, .k3 = 0.0};
  const perception::RadialTangentialDistortion pincushion{
      .k1 = 0.08, .k2 = 0.01, .p1 = 0.0, .p2 = -0.0007, .k3 = 0.0};
  for (const CameraSpec& spec : {CameraSpec::Forward(), CameraSpec::Manipulator()}) {
    for (const auto& distortion : {shipped, strong, pincushion}) {
      const perception::PinholeCamera lens = Lens(spec, distortion);
      const perception::CameraIntrinsics ideal = LensDistortion(lens).ideal().intrinsics();
      // when the map is made both ways, then every pixel takes the same ideal pixel
      EXPECT_EQ(NearestIdealPixels(lens, ideal), NearestIdealPixelsByPixelToNormalised(lens, ideal))
          << spec.name << " k1 " << distortion.k1;
    }
  }
}

}  // namespace
}  // namespace talon::sim
