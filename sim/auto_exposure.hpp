#pragma once

#include <optional>

#include "sim/camera_spec.hpp"

namespace talon::sim {

/// A camera's exposure control: after each frame it moves the product exposure * gain
/// towards the one that would have brought the frame's mean level to the target, in log
/// space with a first-order lag,
///   x_next = x * (target / mean)^alpha,   alpha = 1 - exp(-dt / time_constant),
/// so in a scene of fixed brightness log(mean / target) decays as exp(-t / time_constant).
/// The exposure time takes the change first, up to exposure_max_s; the analogue gain the rest,
/// up to gain_max. With auto exposure off the setting stays at exposure_s and gain 1.
class AutoExposure {
 public:
  explicit AutoExposure(const CameraSpec& spec);

  /// The setting the next frame is exposed with.
  double exposure_s() const { return exposure_s_; }
  double gain() const { return gain_; }
  /// Levels recorded per level of the scene's reference radiance (see LightingSpec):
  /// exposure * gain / reference_exposure.
  double RadianceScale() const { return exposure_s_ * gain_ / reference_exposure_s_; }

  /// Takes in the mean level (0 to 255, all channels) of the frame exposed at time_s with the
  /// current setting, and chooses the next setting.
  void Update(double time_s, double mean_level);

 private:
  bool enabled_ = true;
  double target_ = 110.0;
  double time_constant_s_ = 0.3;
  double exposure_min_s_ = 0.0;
  double exposure_max_s_ = 0.0;
  double gain_max_ = 1.0;
  double frame_period_s_ = 0.0;
  double reference_exposure_s_ = 0.0;
  double exposure_s_ = 0.0;
  double gain_ = 1.0;
  std::optional<double> last_time_s_;
};

}  // namespace talon::sim
