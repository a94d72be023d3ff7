#include "control/safety/geofence.hpp"

#include <cmath>
#include <vector>

#include "control/common/require.hpp"

namespace talon::control {

Geofence::Geofence(const Params& params) : params_(params) {
  TALON_CONTROL_REQUIRE(std::isfinite(params_.z_min_m) && std::isfinite(params_.z_max_m) &&
                            params_.z_max_m > params_.z_min_m,
                        "geofence altitude band must have z_max_m > z_min_m, got ["
                            << params_.z_min_m << ", " << params_.z_max_m << "]");
  TALON_CONTROL_REQUIRE(std::isfinite(params_.decel_max_m_s2) && params_.decel_max_m_s2 > 0.0,
                        "decel_max_m_s2 must be positive, got " << params_.decel_max_m_s2);
  TALON_CONTROL_REQUIRE(std::isfinite(params_.reaction_time_s) && params_.reaction_time_s > 0.0,
                        "reaction_time_s must be positive, got " << params_.reaction_time_s);
  TALON_CONTROL_REQUIRE(std::isfinite(params_.return_speed_m_s) && params_.return_speed_m_s > 0.0,
                        "return_speed_m_s must be positive, got " << params_.return_speed_m_s);
  for (const HalfPlane& plane : params_.area.EdgeHalfPlanes()) {
    walls_.push_back(
        Wall{Eigen::Vector3d(plane.normal_W.x(), plane.normal_W.y(), 0.0), plane.offset_m});
  }
  walls_.push_back(Wall{Eigen::Vector3d::UnitZ(), params_.z_max_m});
  walls_.push_back(Wall{-Eigen::Vector3d::UnitZ(), -params_.z_min_m});
}

std::string Geofence::WallName(size_t index) const {
  const size_t edges = walls_.size() - 2;
  if (index < edges) return "edge " + std::to_string(index);
  return index == edges ? "ceiling" : "floor";
}

double Geofence::MaxSpeedToward_m_s(double distance_m) const {
  if (distance_m <= 0.0) return 0.0;
  const double a = params_.decel_max_m_s2;
  const double a_tau = a * params_.reaction_time_s;
  return -a_tau + std::sqrt(a_tau * a_tau + 2.0 * a * distance_m);
}

bool Geofence::Contains(const Eigen::Vector3d& p_WB) const {
  return params_.area.Contains(p_WB.head<2>(), 0.0) && p_WB.z() >= params_.z_min_m &&
         p_WB.z() <= params_.z_max_m;
}

void Geofence::RequireAltitudeInside(double altitude_m) const {
  TALON_CONTROL_REQUIRE(
      std::isfinite(altitude_m) && altitude_m >= params_.z_min_m && altitude_m <= params_.z_max_m,
      "altitude " << altitude_m << " m is outside the geofence band [" << params_.z_min_m << ", "
                  << params_.z_max_m << "] m");
}

bool Geofence::IsSafe(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB) const {
  return IsSafeWithin(p_WB, v_WB, 0.0);
}

bool Geofence::IsSafeWithin(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB,
                            double margin_m) const {
  const double stop_factor_s =
      params_.reaction_time_s + v_WB.norm() / (2.0 * params_.decel_max_m_s2);
  for (const Wall& wall : walls_) {
    const double distance_m = wall.offset_m - wall.outward_W.dot(p_WB) - margin_m;
    if (distance_m < 0.0) return false;
    const double toward = wall.outward_W.dot(v_WB);
    if (toward > 0.0 && toward * stop_factor_s > distance_m) return false;
  }
  return true;
}

Eigen::Vector3d Geofence::CapTowardWalls(const Eigen::Vector3d& p_WB,
                                         const Eigen::Vector3d& v_WB) const {
  // Removing the excess along one wall's normal can add speed toward another (in an acute
  // corner), so sweep a few times; what is left over the blend below takes care of.
  Eigen::Vector3d v = v_WB;
  for (int sweep = 0; sweep < 3; ++sweep) {
    for (const Wall& wall : walls_) {
      const double cap = MaxSpeedToward_m_s(wall.offset_m - wall.outward_W.dot(p_WB));
      const double excess = wall.outward_W.dot(v) - cap;
      if (excess > 0.0) v -= excess * wall.outward_W;
    }
  }
  return v;
}

namespace {

// The margin keeps an answer safe when the caller recomputes the step in a different order of
// floating-point operations; the bisection in Filter ends right at the boundary.
constexpr double kMargin_m = 1e-6;

// v moved toward wanted by at most budget: what the vehicle flies next period.
Eigen::Vector3d Reachable(const Eigen::Vector3d& v, const Eigen::Vector3d& wanted, double budget) {
  Eigen::Vector3d change = wanted - v;
  if (change.norm() > budget) change *= budget / change.norm();
  return v + change;
}

}  // namespace

bool Geofence::SafeAfterStep(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_next,
                             double dt_s) const {
  return IsSafeWithin(p_WB + v_next * dt_s, v_next, kMargin_m);
}

std::string Geofence::OutsideWalls(const Eigen::Vector3d& p_WB, Eigen::Vector3d& v_return) const {
  std::string names;
  v_return.setZero();
  for (size_t i = 0; i < walls_.size(); ++i) {
    if (walls_[i].offset_m - walls_[i].outward_W.dot(p_WB) >= 0.0) continue;
    v_return -= params_.return_speed_m_s * walls_[i].outward_W;
    names += (names.empty() ? "outside: " : ", ") + WallName(i);
  }
  return names;
}

std::string Geofence::LimitingWalls(const Eigen::Vector3d& p_next,
                                    const Eigen::Vector3d& v_next) const {
  std::string names;
  const double stop_factor_s =
      params_.reaction_time_s + v_next.norm() / (2.0 * params_.decel_max_m_s2);
  for (size_t i = 0; i < walls_.size(); ++i) {
    const double distance_m = walls_[i].offset_m - walls_[i].outward_W.dot(p_next);
    if (walls_[i].outward_W.dot(v_next) * stop_factor_s > distance_m) {
      names += (names.empty() ? "braking for " : ", ") + WallName(i);
    }
  }
  return names;
}

Geofence::Result Geofence::Filter(const UavState& state, const VelocityCommand& command,
                                  double dt_s) const {
  const Eigen::Vector3d& p = state.p_WB;
  const Eigen::Vector3d& v = state.v_WB;
  TALON_CONTROL_REQUIRE(p.allFinite() && v.allFinite(),
                        "geofence: vehicle position or velocity is not finite");
  TALON_CONTROL_REQUIRE(command.v_WB.allFinite() && std::isfinite(command.yaw_rate_rad_s),
                        "geofence: command is not finite");
  TALON_CONTROL_REQUIRE(std::isfinite(dt_s) && dt_s > 0.0,
                        "geofence: dt_s must be positive, got " << dt_s);
  Result result;
  result.command = command;
  const double budget = params_.decel_max_m_s2 * dt_s;

  Eigen::Vector3d v_return = Eigen::Vector3d::Zero();
  result.reason = OutsideWalls(p, v_return);
  if (!result.reason.empty()) {
    result.outside = true;
    result.acted = true;
    // The target itself, not a step toward it: an autopilot that lags its commands would
    // otherwise be told, tick after tick, to keep nearly the velocity that took it out.
    result.command.v_WB = v_return;
    return result;
  }

  // What the vehicle would fly next period if we let the command through.
  const Eigen::Vector3d v_next = Reachable(v, command.v_WB, budget);
  if (SafeAfterStep(p, v_next, dt_s)) return result;
  result.acted = true;
  result.reason = LimitingWalls(p + v_next * dt_s, v_next);

  const Eigen::Vector3d v_capped_target = CapTowardWalls(p, command.v_WB);
  const Eigen::Vector3d v_capped = Reachable(v, v_capped_target, budget);
  if (SafeAfterStep(p, v_capped, dt_s)) {
    result.command.v_WB = v_capped_target;
    return result;
  }
  // Braking straight, |v| less a * dt along v, is safe from any safe state; blend from it
  // toward the capped command as far as stays safe. Both are within the budget of v, so
  // every blend is too.
  const double speed = v.norm();
  const Eigen::Vector3d v_brake =
      speed > budget ? Eigen::Vector3d(v * (1.0 - budget / speed)) : Eigen::Vector3d::Zero();
  if (!SafeAfterStep(p, v_brake, dt_s)) {
    // Only from a state that was not safe, or within the margin of it (a jump in the
    // estimate, a gust): brake as hard as allowed.
    // Stop: the autopilot brakes at its own limit, at least decel_max.
    result.command.v_WB = Eigen::Vector3d::Zero();
    result.reason += "; cannot stop inside, braking";
    return result;
  }
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (SafeAfterStep(p, v_brake + mid * (v_capped - v_brake), dt_s) ? lo : hi) = mid;
  }
  result.command.v_WB = v_brake + lo * (v_capped - v_brake);
  return result;
}

}  // namespace talon::control
