#include "perception/camera/camera_intrinsics.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace talon::perception {

CameraIntrinsics CameraIntrinsics::FromHorizontalFov(int width_px, int height_px, double hfov_rad) {
  if (width_px <= 0 || height_px <= 0) {
    throw std::invalid_argument("CameraIntrinsics::FromHorizontalFov: image size " +
                                std::to_string(width_px) + "x" + std::to_string(height_px) +
                                " must be positive in both dimensions");
  }
  if (!std::isfinite(hfov_rad) || hfov_rad <= 0 || hfov_rad >= std::numbers::pi) {
    throw std::invalid_argument("CameraIntrinsics::FromHorizontalFov: horizontal field of view " +
                                std::to_string(hfov_rad) +
                                " rad must lie strictly between 0 and pi");
  }
  CameraIntrinsics intrinsics;
  intrinsics.width_px = width_px;
  intrinsics.height_px = height_px;
  intrinsics.fx_px = 0.5 * width_px / std::tan(0.5 * hfov_rad);
  intrinsics.fy_px = intrinsics.fx_px;
  intrinsics.cx_px = 0.5 * (width_px - 1);
  intrinsics.cy_px = 0.5 * (height_px - 1);
  return intrinsics;
}

double CameraIntrinsics::HorizontalFov_rad() const {
  return 2.0 * std::atan(0.5 * width_px / fx_px);
}

namespace {

void RequireFinite(double value, const char* name) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("CameraIntrinsics: ") + name + " is " +
                                std::to_string(value) + ", expected a finite number");
  }
}

}  // namespace

void ValidateIntrinsics(const CameraIntrinsics& intrinsics) {
  if (intrinsics.width_px <= 0 || intrinsics.height_px <= 0) {
    throw std::invalid_argument(
        "CameraIntrinsics: image size " + std::to_string(intrinsics.width_px) + "x" +
        std::to_string(intrinsics.height_px) + " must be positive in both dimensions");
  }
  RequireFinite(intrinsics.fx_px, "fx_px");
  RequireFinite(intrinsics.fy_px, "fy_px");
  RequireFinite(intrinsics.cx_px, "cx_px");
  RequireFinite(intrinsics.cy_px, "cy_px");
  if (intrinsics.fx_px <= 0 || intrinsics.fy_px <= 0) {
    throw std::invalid_argument(
        "CameraIntrinsics: focal lengths fx_px=" + std::to_string(intrinsics.fx_px) +
        " fy_px=" + std::to_string(intrinsics.fy_px) +
        " must both be positive (did you forget FromHorizontalFov?)");
  }
  const auto& d = intrinsics.distortion;
  RequireFinite(d.k1, "distortion.k1");
  RequireFinite(d.k2, "distortion.k2");
  RequireFinite(d.p1, "distortion.p1");
  RequireFinite(d.p2, "distortion.p2");
  RequireFinite(d.k3, "distortion.k3");
}

}  // namespace talon::perception
