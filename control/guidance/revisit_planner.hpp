#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "control/common/uav_state.hpp"
#include "control/common/velocity_command.hpp"
#include "control/guidance/yaw_controller.hpp"
#include "control/safety/geofence.hpp"
#include "control/safety/pole_clearance.hpp"

namespace talon::control {

/// Revisit a recorded balloon to confirm it popped: a stand-off viewpoint G facing the
/// balloon T, on the horizontal line from T toward the vehicle (so the approach is short and
/// the view is the one the vehicle last had), at the balloon's height so it sits on the
/// optical axis of a level camera; then velocity and yaw-rate commands to get there and look.
/// If the fence is given and G falls outside it (less a margin), G swings round T, alternating
/// sides in 10 degree steps, to the first point inside. Given known poles, it swings on past
/// points within pole_clearance_m of one (the clearance filter would keep the vehicle from
/// ever arriving there); if every point inside the fence is near a pole, the first inside.
class RevisitPlanner {
 public:
  struct Params {
    double standoff_m = 4.0;
    std::optional<double> altitude_m;  ///< Viewpoint height; by default the balloon's.
    double speed_max_m_s = 2.0;
    double accel_max_m_s2 = 1.0;
    double arrive_tolerance_m = 0.3;
    double yaw_tolerance_rad = 0.1;
    double fence_margin_m = 1.0;
    /// Horizontal distance a viewpoint keeps from the known poles it is given.
    double pole_clearance_m = 2.0;
    YawController yaw;
  };

  struct Viewpoint {
    Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();
    double yaw_WG_rad = 0.0;  ///< Heading that faces the balloon.
  };

  struct Output {
    VelocityCommand command;
    bool arrived = false;  ///< At the viewpoint and facing the balloon: time to look.
  };

  /// Throws std::invalid_argument on non-positive stand-off, limits or tolerances.
  explicit RevisitPlanner(const Params& params);

  /// The viewpoint for balloon p_WT seen from vehicle p_WB; nullopt when no viewpoint at
  /// the stand-off lies inside the fence (the leaf returns FAILURE with that reason).
  std::optional<Viewpoint> ComputeViewpoint(const Eigen::Vector3d& p_WT,
                                            const Eigen::Vector3d& p_WB,
                                            const Geofence* fence = nullptr,
                                            const std::vector<PoleObstacle>& poles = {}) const;

  /// Commands toward the viewpoint: speed min(speed_max, sqrt(2 * accel_max * distance))
  /// so it stops there, and yaw toward the viewpoint's heading.
  Output Command(const UavState& state, const Viewpoint& viewpoint) const;

 private:
  Params params_;
};

}  // namespace talon::control
