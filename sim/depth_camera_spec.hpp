#pragma once

#include <string>

#include "perception/camera/camera_intrinsics.hpp"

namespace talon::sim {

/// Immutable description of a UAV's depth camera, a RealSense D435 as its SDK delivers it
/// with "align depth to colour" and the decimation filter: a depth image registered to one
/// colour camera (same optical centre and axes), an ideal pinhole of its own resolution and
/// field of view. Depth is z along the optical axis in metres, CV_32FC1, 0 where invalid
/// (RealSense's convention). Per valid pixel the stereo error has
///   sigma_z = z^2 * subpixel_px / (fx_full_px * baseline_m),
/// fx_full_px the focal length at the sensor's full resolution (decimation x this image's).
/// Invalid: no surface, z < min_depth_m, z > max_depth_m, a 4-neighbour's depth differing by
/// more than max(edge_min_m, edge_fraction * z) (stereo occlusion at depth edges), and a
/// random invalid_fraction of the rest. See sim/SCENARIO_FORMAT.md for the defaults' reasons.
struct DepthCameraSpec {
  bool enabled = true;
  /// The colour camera the depth image is registered to.
  std::string camera = "forward";
  int width_px = 212;
  int height_px = 120;
  double hfov_rad = 1.5184364492350666;  // 87 deg
  double vfov_rad = 1.0122909661567112;  // 58 deg
  /// The decimation filter's factor: the stereo matcher runs at decimation x the size.
  int decimation = 4;
  double rate_hz = 15.0;
  /// From exposure to delivery.
  double latency_s = 0.03;
  double min_depth_m = 0.28;
  double max_depth_m = 10.0;
  double baseline_m = 0.050;
  double subpixel_px = 0.08;
  double edge_fraction = 0.1;
  double edge_min_m = 0.05;
  double invalid_fraction = 0.01;
  /// A net is seen where its cords cover at least this fraction of a pixel's footprint;
  /// elsewhere the pixel sees through the mesh.
  double net_coverage_min = 0.5;

  /// Ideal pinhole: fx from hfov_rad across width_px, fy from vfov_rad across height_px,
  /// principal point at the image centre.
  perception::CameraIntrinsics Intrinsics() const;
  /// The stereo noise at depth z_m (the formula above).
  double NoiseStd_m(double z_m) const;
};

}  // namespace talon::sim
