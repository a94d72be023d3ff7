#pragma once

#include <Eigen/Core>
#include <optional>

#include "nodes/platform/platform.hpp"

namespace talon::nodes {

/// Which way the wind blows, from how the vehicle leans when it holds still: to stay put in
/// wind a multirotor tilts its thrust upwind, so the horizontal part of its body z axis,
/// averaged over the moments it is slow, points into the wind. Slow moments only, because
/// accelerating tilts it too. The mission needs the direction only (to approach balloons from
/// downwind, where a pole freed of its balloon springs away from the vehicle), not the speed.
class HoverWindEstimate {
 public:
  struct Params {
    double max_speed_m_s = 0.4;  ///< Slower than this horizontally counts as holding still.
    double time_constant_s = 8.0;
    /// Below this mean tilt the wind is too weak to tell (IMU tilt bias is about 0.3 deg).
    double min_tilt_rad = 0.015;
  };

  HoverWindEstimate() : HoverWindEstimate(Params{}) {}
  explicit HoverWindEstimate(const Params& params) : params_(params) {}

  void Update(const PoseEstimate& pose, double dt_s);
  /// Unit vector the wind blows toward, in the world's horizontal plane; nullopt until the
  /// vehicle has held still long enough in enough wind.
  std::optional<Eigen::Vector2d> downwind_W() const;
  const Eigen::Vector2d& mean_tilt_W() const { return mean_tilt_W_; }
  double observed_s() const { return observed_s_; }

 private:
  Params params_;
  Eigen::Vector2d mean_tilt_W_ = Eigen::Vector2d::Zero();
  double observed_s_ = 0.0;
};

}  // namespace talon::nodes
