#pragma once

#include <Eigen/Core>
#include <vector>

#include "perception/camera/pinhole_camera.hpp"

namespace talon::sim {

/// The ideal pixel each pixel of the lens takes, row by row: the nearest one to
/// f * PixelToNormalised(lens_px) + c_ideal, clamped to the ideal image (LensDistortion's map).
/// Newton's method with the model's exact Jacobian, started from the pixel before it on the
/// row, converges in two or three steps where PixelToNormalised (a numerical Jacobian, from the
/// distorted point) takes several times as long, which made the map a tenth of a mission's
/// start. A pixel within 1e-6 px of a rounding boundary, or whose solve does not converge, is
/// undistorted by PixelToNormalised itself, so the map is the same as the one it makes.
std::vector<Eigen::Vector2i> NearestIdealPixels(const perception::PinholeCamera& lens,
                                                const perception::CameraIntrinsics& ideal);

/// The same map, every pixel by PixelToNormalised (the reference the fast one must equal).
std::vector<Eigen::Vector2i> NearestIdealPixelsByPixelToNormalised(
    const perception::PinholeCamera& lens, const perception::CameraIntrinsics& ideal);

}  // namespace talon::sim
