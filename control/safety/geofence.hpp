#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "control/common/uav_state.hpp"
#include "control/common/velocity_command.hpp"
#include "control/geometry/convex_polygon.hpp"

namespace talon::control {

/// Keeps a vehicle inside a convex polygon (a box is one) and an altitude band by filtering
/// every velocity command, knowing the vehicle's present velocity and the control period.
///
/// A velocity v at p is safe when braking straight along it, after a reaction time tau, stops
/// inside: for every wall at distance d with outward normal n, (n . v) * (tau + |v| / (2 a))
/// <= d, a = decel_max. (Straight-line braking keeps to the segment from p to the stop point,
/// which a convex fence contains when it contains both ends.) The filter passes a command
/// unchanged when the velocity the vehicle reaches in one period, from v toward the command
/// at up to a, is safe where it takes the vehicle. Otherwise it first removes the excess
/// speed toward each wall (keeping speed along walls), and if that is still unsafe, blends
/// toward braking straight (|v| reduced by a * dt), which is always safe from a safe state.
/// When the cap is enough, or braking straight is needed, the filter sends the target (the
/// capped command, or zero) rather than one period's step toward it: a real autopilot lags its
/// commands, and a step measured from its present velocity would keep telling it to fly on.
/// The vehicle approaches the target at its own limit, at least decel_max.
///
/// Guarantee (what geofence_test checks over many random states and commands): a vehicle
/// whose velocity moves toward the filtered command by at most decel_max * dt per period
/// dt (any direction), and moves by its new velocity times dt, never leaves the fence if it
/// starts in a safe state. Outside the fence (after a fault or a jump in the estimate) the
/// command is back inward at return_speed_m_s across each violated wall.
class Geofence {
 public:
  struct Params {
    ConvexPolygon area = ConvexPolygon::Box({0.0, 0.0}, {100.0, 40.0});  ///< MBZIRC arena.
    double z_min_m = 0.5;
    double z_max_m = 20.0;
    double decel_max_m_s2 = 1.0;
    double reaction_time_s = 0.1;  ///< Autopilot latency before braking starts.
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

  /// Filters the command for one control period of dt_s from the vehicle's state (position
  /// and velocity). Throws std::invalid_argument on NaN or dt_s <= 0.
  Result Filter(const UavState& state, const VelocityCommand& command, double dt_s) const;

  /// Speed straight at a wall from which the vehicle stops within distance_m:
  /// -a tau + sqrt((a tau)^2 + 2 a d); zero for d <= 0.
  double MaxSpeedToward_m_s(double distance_m) const;

  /// Inside, and braking straight along v_WB stops inside.
  bool IsSafe(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB) const;

  bool Contains(const Eigen::Vector3d& p_WB) const;

  /// Throws std::invalid_argument, with the band, when altitude_m is outside it.
  void RequireAltitudeInside(double altitude_m) const;

 private:
  /// One wall in 3D: inside is outward_W . p <= offset_m. Edges first, then ceiling, floor.
  struct Wall {
    Eigen::Vector3d outward_W = Eigen::Vector3d::UnitX();
    double offset_m = 0.0;
  };
  std::string WallName(size_t index) const;
  bool IsSafeWithin(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB,
                    double margin_m) const;
  bool SafeAfterStep(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_next, double dt_s) const;
  /// Names of the walls p_WB is outside of ("outside: edge 1, floor"), empty when inside;
  /// sets v_return to return_speed_m_s inward across each.
  std::string OutsideWalls(const Eigen::Vector3d& p_WB, Eigen::Vector3d& v_return) const;
  /// Names of the walls the stop from (p_next, v_next) would cross ("braking for edge 2").
  std::string LimitingWalls(const Eigen::Vector3d& p_next, const Eigen::Vector3d& v_next) const;
  /// The command with its speed toward each wall cut to MaxSpeedToward_m_s.
  Eigen::Vector3d CapTowardWalls(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB) const;

  Params params_;
  std::vector<Wall> walls_;
};

}  // namespace talon::control
