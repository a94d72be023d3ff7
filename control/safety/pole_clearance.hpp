#pragma once

#include <Eigen/Core>
#include <vector>

#include "control/common/uav_state.hpp"
#include "control/common/velocity_command.hpp"

namespace talon::control {

/// A vertical obstacle from the ground up to top_z_m: a balloon's pole (and the balloon).
struct PoleObstacle {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
  double top_z_m = 0.0;
  /// Kept this much further off than the filter's clearance_m: how far the pole may be from
  /// p_W (the estimate it was placed by has drifted since).
  double extra_clearance_m = 0.0;
};

/// Keeps the vehicle's body a clearance away from known poles, as a filter on velocity
/// commands. A pole counts while the vehicle is below its top plus overfly_margin_m. When the
/// vehicle, continuing at the commanded velocity for lookahead_s, would come closer than
/// clearance_m, the part of the command toward the pole is removed (the command slides round
/// it) and, head on, a sideways step is added so it does not stall. Inside the clearance the
/// command also pushes straight out at escape_speed_m_s. Poles close together can cancel the
/// whole command (a dead end between them); when the filter takes away most of it, the
/// command climbs at climb_speed_m_s, since above the poles' tops no pole counts. Over a pole
/// (above its top plus the margin, within the clearance) the command may descend no lower
/// than 0.1 m above that height within the look-ahead.
class PoleClearance {
 public:
  struct Params {
    double clearance_m = 1.5;
    /// Above the top by this much a pole is passed over (the body's half height, the height
    /// estimate's error and the pole's sway); over it within the clearance, no descent.
    double overfly_margin_m = 1.2;
    double lookahead_s = 1.5;
    double escape_speed_m_s = 0.5;
    double climb_speed_m_s = 0.8;
  };
  struct Result {
    VelocityCommand command;
    bool acted = false;
  };

  /// Throws std::invalid_argument on non-positive parameters.
  explicit PoleClearance(const Params& params);
  Result Filter(const UavState& state, const VelocityCommand& command,
                const std::vector<PoleObstacle>& poles) const;

 private:
  Params params_;
};

}  // namespace talon::control
