#include "control/safety/geofence.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "control/common/require.hpp"

namespace talon::control {
namespace {

// One wall of the fence in 3D: inside is outward_W . p <= offset_m.
struct Wall {
  Eigen::Vector3d outward_W = Eigen::Vector3d::UnitX();
  double offset_m = 0.0;
  std::string name;
};

std::vector<Wall> Walls(const Geofence::Params& params) {
  std::vector<Wall> walls;
  const std::vector<HalfPlane> planes = params.area.EdgeHalfPlanes();
  for (size_t i = 0; i < planes.size(); ++i) {
    walls.push_back(Wall{Eigen::Vector3d(planes[i].normal_W.x(), planes[i].normal_W.y(), 0.0),
                         planes[i].offset_m, "edge " + std::to_string(i)});
  }
  walls.push_back(Wall{Eigen::Vector3d::UnitZ(), params.z_max_m, "ceiling"});
  walls.push_back(Wall{-Eigen::Vector3d::UnitZ(), -params.z_min_m, "floor"});
  return walls;
}

}  // namespace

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

Geofence::Result Geofence::Filter(const Eigen::Vector3d& p_WB,
                                  const VelocityCommand& command) const {
  TALON_CONTROL_REQUIRE(p_WB.allFinite(), "geofence: vehicle position is not finite");
  TALON_CONTROL_REQUIRE(command.v_WB.allFinite() && std::isfinite(command.yaw_rate_rad_s),
                        "geofence: command is not finite");
  const std::vector<Wall> walls = Walls(params_);
  Result result;
  result.command = command;

  Eigen::Vector3d v_return = Eigen::Vector3d::Zero();
  std::ostringstream reason;
  for (const Wall& wall : walls) {
    if (wall.offset_m - wall.outward_W.dot(p_WB) < 0.0) {
      v_return -= params_.return_speed_m_s * wall.outward_W;
      reason << (result.outside ? ", " : "outside: ") << wall.name;
      result.outside = true;
    }
  }
  if (result.outside) {
    result.command.v_WB = v_return;
    result.acted = true;
    result.reason = reason.str();
    return result;
  }

  // Cap the speed toward each wall. Removing the excess along one wall's normal can add
  // speed toward another (in an acute corner), so sweep a few times, then scale the whole
  // command toward zero, which satisfies every cap because zero does.
  Eigen::Vector3d v = command.v_WB;
  std::vector<double> cap(walls.size());
  for (size_t i = 0; i < walls.size(); ++i) {
    cap[i] = MaxSpeedToward_m_s(walls[i].offset_m - walls[i].outward_W.dot(p_WB));
  }
  const char* separator = "";
  for (int sweep = 0; sweep < 3; ++sweep) {
    for (size_t i = 0; i < walls.size(); ++i) {
      const double excess = walls[i].outward_W.dot(v) - cap[i];
      if (excess > 0.0) {
        v -= excess * walls[i].outward_W;
        if (sweep == 0) {
          reason << separator << "braking for " << walls[i].name;
          separator = ", ";
        }
      }
    }
  }
  double scale = 1.0;
  for (size_t i = 0; i < walls.size(); ++i) {
    const double toward = walls[i].outward_W.dot(v);
    if (toward > cap[i]) scale = std::min(scale, cap[i] / toward);
  }
  v *= scale;
  result.acted = (v - command.v_WB).norm() > 1e-12;
  if (result.acted) result.reason = reason.str();
  result.command.v_WB = v;
  return result;
}

}  // namespace talon::control
