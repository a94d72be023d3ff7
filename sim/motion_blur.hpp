#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace talon::sim {

/// How far the image moves during one exposure, at the centre of the image, for a camera
/// turning at w_C and moving at v_C (both of C relative to the world, expressed in C) past
/// scene points at depth_m: a still point P_C moves as dP_C/dt = -v_C - w_C x P_C, so on the
/// optical axis
///   blur_px = exposure_s * focal_px * (-w_y - v_x / depth_m, w_x - v_y / depth_m).
/// Rotation about the axis (w_z) smears the image's edges, not its centre, and is left out.
Eigen::Vector2d BlurVector_px(double focal_px, const Eigen::Vector3d& w_C,
                              const Eigen::Vector3d& v_C, double depth_m, double exposure_s);

/// Averages the image along blur_px: n = ceil(length) + 1 copies of it shifted evenly from
/// -blur_px / 2 to +blur_px / 2 (to the nearest pixel), the image's edge extended. A shorter
/// blur than a pixel is left undone. scratch is reused from frame to frame.
void ApplyMotionBlur(const Eigen::Vector2d& blur_px, cv::Mat& image, cv::Mat& scratch);

}  // namespace talon::sim
