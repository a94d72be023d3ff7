#pragma once

namespace talon::perception {

/// Brown-Conrady radial-tangential distortion coefficients, OpenCV's order and meaning:
/// with (x, y) the normalised image point and r2 = x^2 + y^2,
///   x_d = x (1 + k1 r2 + k2 r2^2 + k3 r2^3) + 2 p1 x y + p2 (r2 + 2 x^2)
///   y_d = y (1 + k1 r2 + k2 r2^2 + k3 r2^3) + p1 (r2 + 2 y^2) + 2 p2 x y
/// All zero means an ideal pinhole.
struct RadialTangentialDistortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;

  /// True when every coefficient is zero, so projection can skip the distortion step.
  bool IsZero() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
};

/// Pinhole intrinsics. Pixel coordinates follow OpenCV: (0, 0) is the centre of the
/// top-left pixel, u grows right, v grows down; the image spans [-0.5, width_px - 0.5) in u.
struct CameraIntrinsics {
  int width_px = 640;
  int height_px = 480;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  RadialTangentialDistortion distortion;

  /// Square pixels, no distortion, principal point at the image centre
  /// ((width_px - 1) / 2, (height_px - 1) / 2), and fx chosen so that the horizontal field
  /// of view across the full image width (edge to edge) is hfov_rad:
  /// fx = (width_px / 2) / tan(hfov_rad / 2). Throws std::invalid_argument on a size that
  /// is not positive or a field of view outside (0, pi).
  static CameraIntrinsics FromHorizontalFov(int width_px, int height_px, double hfov_rad);

  /// Horizontal field of view edge to edge, from fx and the width (ignores distortion).
  double HorizontalFov_rad() const;
};

/// Throws std::invalid_argument naming the first bad field (size not positive, focal length
/// not positive, a non-finite value). Used by PinholeCamera's constructor.
void ValidateIntrinsics(const CameraIntrinsics& intrinsics);

}  // namespace talon::perception
