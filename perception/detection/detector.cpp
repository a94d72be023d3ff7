#include "perception/detection/detector.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace talon::perception {

DetectorContext DetectorContext::FromCameraAttitude(const PinholeCamera& camera,
                                                    const Eigen::Matrix3d& R_WC) {
  // A ray (0, y, 1) in C (centre column, undistorted) is horizontal in W when
  // R_WC(2, 1) * y + R_WC(2, 2) = 0.
  DetectorContext context;
  const double r21 = R_WC(2, 1);
  if (std::abs(r21) < 1e-9) return context;
  const double y = -R_WC(2, 2) / r21;
  const Eigen::Vector3d ray_C(0.0, y, 1.0);
  // Only a horizon in front of the camera (ray z > 0 in C after the sign of the solution).
  const auto pixel = camera.ProjectToPixel(ray_C);
  if (pixel && std::isfinite(pixel->y())) context.horizon_row_px = pixel->y();
  return context;
}

void RequireBgrImage(const cv::Mat& image_bgr, const char* who) {
  if (image_bgr.empty() || image_bgr.type() != CV_8UC3) {
    throw std::invalid_argument(std::string(who) +
                                ": expected a non-empty 8-bit 3-channel BGR image");
  }
}

}  // namespace talon::perception
