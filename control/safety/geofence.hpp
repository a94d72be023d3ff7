#pragma once

#include <Eigen/Core>
#include <string>

#include "control/common/velocity_command.hpp"
#include "control/geometry/convex_polygon.hpp"

namespace talon::control {

/// Keeps a vehicle inside a convex polygon (a box is one) and an altitude band by filtering
/// every velocity command. For each wall at distance d inside, the command's speed toward
/// it is capped at the speed from which the vehicle can still stop in d, braking at
/// decel_max after a reaction time tau (the control period plus autopilot latency):
///   u_max(d) = -a * tau + sqrt((a * tau)^2 + 2 * a * d),  i.e.  d = u * tau + u^2 / (2 a).
/// Speed along walls is kept. Guarantee: a vehicle whose velocity follows the filtered
/// command with acceleration up to decel_max, commanded every period <= tau, and which
/// starts with its velocity within these caps, never leaves the fence. Outside the fence
/// (after a fault or a bad estimate) the command is replaced by one back inward at
/// return_speed_m_s across each violated wall.
class Geofence {
 public:
  struct Params {
    ConvexPolygon area = ConvexPolygon::Box({0.0, 0.0}, {100.0, 40.0});  ///< MBZIRC arena.
    double z_min_m = 0.5;
    double z_max_m = 20.0;
    double decel_max_m_s2 = 1.0;
    double reaction_time_s = 0.1;
    double return_speed_m_s = 0.5;
  };

  struct Result {
    VelocityCommand command;
    bool acted = false;    ///< The command was changed.
    bool outside = false;  ///< The vehicle is outside the fence.
    std::string reason;    ///< Which wall limited the command, for the trace; empty if none.
  };

  /// Throws std::invalid_argument when the band is empty or not finite, or the
  /// deceleration, reaction time or return speed is not positive.
  explicit Geofence(const Params& params);

  const Params& params() const { return params_; }

  /// Filters one command at vehicle position p_WB. Throws std::invalid_argument on NaN.
  Result Filter(const Eigen::Vector3d& p_WB, const VelocityCommand& command) const;

  /// u_max(d) above; zero for d <= 0.
  double MaxSpeedToward_m_s(double distance_m) const;

  bool Contains(const Eigen::Vector3d& p_WB) const;

  /// Throws std::invalid_argument, with the band, when altitude_m is outside it.
  void RequireAltitudeInside(double altitude_m) const;

 private:
  Params params_;
};

}  // namespace talon::control
