#include "sim/depth_camera_spec.hpp"

#include <cmath>

namespace talon::sim {

perception::CameraIntrinsics DepthCameraSpec::Intrinsics() const {
  perception::CameraIntrinsics k =
      perception::CameraIntrinsics::FromHorizontalFov(width_px, height_px, hfov_rad);
  k.fy_px = 0.5 * height_px / std::tan(0.5 * vfov_rad);
  return k;
}

double DepthCameraSpec::NoiseStd_m(double z_m) const {
  const double fx_full_px = decimation * Intrinsics().fx_px;
  return z_m * z_m * subpixel_px / (fx_full_px * baseline_m);
}

}  // namespace talon::sim
