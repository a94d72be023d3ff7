#include "control/team/separation_filter.hpp"

#include <algorithm>
#include <cmath>

#include "control/common/require.hpp"

namespace talon::control {
namespace {

// A neighbour extrapolated to now, as one constraint sees it.
struct Encounter {
  int id = 0;
  double distance_m = 0.0;
  Eigen::Vector3d u_W = Eigen::Vector3d::UnitX();  // Unit, from the neighbour to us.
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();   // The neighbour's reported velocity.
  double age_s = 0.0;                              // Of its report, as extrapolated.
  bool mission_over = false;
};

bool PositiveFinite(double x) {
  return std::isfinite(x) && x > 0.0;
}

// From the neighbour to us; when both are at one point, away from the velocity we share with
// it (the neighbour computes the opposite), else +x: there is no better guess left.
Eigen::Vector3d UnitAway(const Eigen::Vector3d& p_NB_W, const Eigen::Vector3d& v_rel_W) {
  const double d = p_NB_W.norm();
  if (d > 1e-9) return p_NB_W / d;
  if (v_rel_W.norm() > 1e-9) return -v_rel_W.normalized();
  return Eigen::Vector3d::UnitX();
}

}  // namespace

SeparationFilter::SeparationFilter(const Params& params) : params_(params) {
  TALON_CONTROL_REQUIRE(PositiveFinite(params.separation_m),
                        "separation_m must be finite and > 0, got " << params.separation_m);
  TALON_CONTROL_REQUIRE(PositiveFinite(params.horizon_s),
                        "horizon_s must be finite and > 0, got " << params.horizon_s);
  TALON_CONTROL_REQUIRE(
      PositiveFinite(params.influence_m) && params.influence_m > params.separation_m,
      "influence_m must be finite and > separation_m (" << params.separation_m << "), got "
                                                        << params.influence_m);
  TALON_CONTROL_REQUIRE(PositiveFinite(params.escape_speed_m_s),
                        "escape_speed_m_s must be finite and > 0, got " << params.escape_speed_m_s);
  TALON_CONTROL_REQUIRE(
      PositiveFinite(params.sidestep_speed_m_s),
      "sidestep_speed_m_s must be finite and > 0, got " << params.sidestep_speed_m_s);
  TALON_CONTROL_REQUIRE(PositiveFinite(params.max_report_age_s),
                        "max_report_age_s must be finite and > 0, got " << params.max_report_age_s);
  TALON_CONTROL_REQUIRE(
      std::isfinite(params.stale_margin_m_s) && params.stale_margin_m_s >= 0.0,
      "stale_margin_m_s must be finite and >= 0, got " << params.stale_margin_m_s);
}

SeparationFilter::Result SeparationFilter::Filter(const UavState& own, double time_s,
                                                  const VelocityCommand& command,
                                                  const std::vector<Neighbour>& neighbours) const {
  TALON_CONTROL_REQUIRE(own.p_WB.allFinite() && own.v_WB.allFinite(),
                        "own position and velocity must be finite");
  TALON_CONTROL_REQUIRE(std::isfinite(time_s), "time_s must be finite, got " << time_s);
  TALON_CONTROL_REQUIRE(command.v_WB.allFinite() && std::isfinite(command.yaw_rate_rad_s),
                        "velocity command must be finite");
  std::vector<Encounter> encounters;
  for (const Neighbour& n : neighbours) {
    TALON_CONTROL_REQUIRE(n.p_W.allFinite() && n.v_W.allFinite() && std::isfinite(n.time_s),
                          "neighbour " << n.id << " report is not finite");
    // A report from the future (clocks apart) is taken as fresh; a stale one is not carried
    // past max_report_age_s, where its velocity no longer says much.
    const double age_s = std::clamp(time_s - n.time_s, 0.0, params_.max_report_age_s);
    // Since its report the neighbour may have stopped or flown on: it is somewhere on the
    // path from where it was to where its velocity would have carried it, so take the point
    // of that path nearest to us.
    const Eigen::Vector3d path_W = age_s * n.v_W;
    const double along =
        path_W.squaredNorm() > 1e-12
            ? std::clamp((own.p_WB - n.p_W).dot(path_W) / path_W.squaredNorm(), 0.0, 1.0)
            : 0.0;
    const Eigen::Vector3d p_NB_W = own.p_WB - (n.p_W + along * path_W);
    const double d = p_NB_W.norm();
    if (d > params_.influence_m) continue;
    encounters.push_back(
        Encounter{n.id, d, UnitAway(p_NB_W, command.v_WB - n.v_W), n.v_W, age_s, n.mission_over});
  }
  // Farthest first, so that the nearest neighbour's constraint is applied last and holds.
  std::stable_sort(
      encounters.begin(), encounters.end(),
      [](const Encounter& a, const Encounter& b) { return a.distance_m > b.distance_m; });

  Result result;
  result.command = command;
  if (!encounters.empty()) {
    result.nearest_id = encounters.back().id;
    result.nearest_distance_m = encounters.back().distance_m;
  }
  Eigen::Vector3d v_W = command.v_WB;
  for (const Encounter& e : encounters) {
    const double closing_m_s = -e.u_W.dot(v_W);
    // Our half of the gap's closing over the horizon, no faster than escape when inside it,
    // plus whatever the neighbour itself opens by flying away (its approach is its own half).
    const double gap_m = e.distance_m - params_.separation_m;
    const double stale_m = e.mission_over ? 0.0 : params_.stale_margin_m_s * e.age_s;
    const double stale_gap_m = std::max(gap_m - stale_m, 0.0);
    const double share_m_s =
        gap_m > 0.0 ? 0.5 * stale_gap_m / params_.horizon_s
                    : std::max(0.5 * gap_m / params_.horizon_s, -params_.escape_speed_m_s);
    // Its speed away is credited only as far as its report is fresh: an old one says little
    // of what it does now.
    const double fresh = std::max(0.0, 1.0 - e.age_s / params_.horizon_s);
    const double away_m_s = fresh * std::max(0.0, -e.u_W.dot(e.v_W));
    const double cap_m_s = share_m_s + away_m_s;
    if (closing_m_s <= cap_m_s) continue;
    const double removed_m_s = closing_m_s - cap_m_s;
    const double speed_m_s = v_W.norm();
    v_W += removed_m_s * e.u_W;
    result.acted = true;
    // Head-on the cap alone leaves both hovering nose to nose; turning right of the line to
    // the neighbour is the same rule for both, and since each sees the line reversed they
    // move to opposite sides and pass. (-u_y, u_x, 0) is perpendicular to u, so it adds no
    // closing.
    const Eigen::Vector3d right_W(-e.u_W.y(), e.u_W.x(), 0.0);
    if (closing_m_s > 0.0 && removed_m_s > 0.5 * speed_m_s && right_W.norm() > 1e-6) {
      v_W += params_.sidestep_speed_m_s * right_W.normalized();
    }
  }
  result.command.v_WB = v_W;
  return result;
}

}  // namespace talon::control
