#pragma once

#include <Eigen/Core>
#include <limits>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "perception/camera/pinhole_camera.hpp"
#include "perception/detection/detection.hpp"

namespace talon::perception {

/// What a detector may know about the frame beyond its pixels.
struct DetectorContext {
  /// Image row of the horizon (from the camera's attitude), NaN when unknown. Rows above it
  /// (smaller v) see sky, rows below see ground.
  double horizon_row_px = std::numeric_limits<double>::quiet_NaN();

  /// The horizon's row at the image's centre column for a camera with attitude R_WC
  /// (world ENU, z up): where the ray's world z is zero. NaN when the camera looks
  /// straight up or down, or the horizon row is not finite.
  static DetectorContext FromCameraAttitude(const PinholeCamera& camera,
                                            const Eigen::Matrix3d& R_WC);
};

/// Image in, detections out. Implementations keep scratch buffers between calls, so
/// Detect is not const and one instance serves one thread.
class Detector {
 public:
  virtual ~Detector() = default;

  /// Detects balloons in an 8-bit, 3-channel BGR image. Throws std::invalid_argument on an
  /// empty image or one of another type.
  virtual std::vector<Detection> Detect(const cv::Mat& image_bgr,
                                        const DetectorContext& context) = 0;

  /// Detect with nothing known beyond the pixels.
  std::vector<Detection> Detect(const cv::Mat& image_bgr) { return Detect(image_bgr, {}); }
};

/// Throws std::invalid_argument unless image_bgr is a non-empty CV_8UC3 image. `who` names
/// the caller in the message.
void RequireBgrImage(const cv::Mat& image_bgr, const char* who);

}  // namespace talon::perception
