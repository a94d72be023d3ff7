#pragma once

#include <Eigen/Core>
#include <cmath>

#include "sim/colour.hpp"

namespace talon::sim {

/// The scene's light: where the sun stands and how bright it and the sky are. Colours and
/// albedos in a scenario are the 8-bit levels a camera records at its reference exposure
/// (CameraSpec::reference_exposure_s) for a surface facing a sun of intensity 1; a surface
/// of albedo a, normal n, in sun direction s records a * (ambient + sun_intensity * max(0, n.s)),
/// then scaled by the camera's exposure.
struct LightingSpec {
  /// Where the sun is, counter-clockwise from east (as the wind's direction), and its height
  /// above the horizon. The defaults put it high in the south-west, as on an Abu Dhabi morning.
  double sun_azimuth_rad = 3.979350694547071;     // 228 deg
  double sun_elevation_rad = 0.8726646259971648;  // 50 deg
  /// Direct sunlight on a surface facing the sun (1: the colours as given).
  double sun_intensity = 1.0;
  /// Light from the sky on every surface, shadowed or not, relative to the same scale.
  double ambient = 0.35;
  /// The sky's colour straight up and at the horizon; between them it follows
  /// horizon + (zenith - horizon) * sqrt(sin(elevation)).
  Colour sky_zenith{110, 160, 225};
  Colour sky_horizon{215, 228, 240};

  /// Unit vector from the scene towards the sun, in W.
  Eigen::Vector3d ToSun_W() const {
    const double c = std::cos(sun_elevation_rad);
    return {c * std::cos(sun_azimuth_rad), c * std::sin(sun_azimuth_rad),
            std::sin(sun_elevation_rad)};
  }
};

}  // namespace talon::sim
