#pragma once

#include <Eigen/Core>
#include <vector>

#include "control/common/uav_state.hpp"
#include "control/common/velocity_command.hpp"

namespace talon::control {

/// Another UAV as this one knows it: where it was and how it moved at time_s (from its last
/// report), so that the filter can extrapolate over the report's age.
struct Neighbour {
  int id = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  double time_s = 0.0;
  /// Its mission is over (landed, or holding where it stopped): it will not manoeuvre, so its
  /// report's age costs no stale margin.
  bool mission_over = false;
};

/// Keeps UAVs apart by filtering each one's velocity command, reciprocally: every UAV runs the
/// same filter and takes half of the avoidance, as reciprocal velocity obstacles do.
///
/// For a neighbour at distance d (along unit u from it to us; where it may be now, below), our
/// closing speed toward it, c = -u . v_cmd, is
/// capped at 0.5 * (d - separation_m) / horizon_s + the neighbour's share: its own speed away
/// from us counts for it, in proportion as its report is fresh (1 - age / horizon_s, at
/// least 0), and an approaching neighbour is not charged to us: closing is its own half to
/// give up. Inside separation_m the cap is negative: the command moves us
/// apart at up to escape_speed_m_s. The excess is removed along u only, so the command keeps
/// its motion across the line between the two. When the cap took more than half of a
/// command's speed head-on (the command was closing and more than half its speed was
/// removed), both veer right (seen from above) of the line toward the other by
/// sidestep_speed_m_s, the same rule for everyone, so two UAVs meeting head-on pass each other
/// instead of stopping; the veer is perpendicular to u, so it closes nothing. Distance is 3D,
/// and so is u: a neighbour overhead pushes straight down. A report of age a (at most
/// max_report_age_s; one from the future counts as fresh) places the neighbour anywhere on the
/// path from its reported position to that position plus a times its velocity (it may have
/// stopped, or flown on), and d is from the point of that path nearest to us. Even so an old
/// report misses whatever the neighbour has done since (a turn, a climb, a sprint):
/// outside separation_m, closing is capped as if the gap were shorter by stale_margin_m_s
/// times that age, down to no closing at all (none for a neighbour whose mission is over); the
/// margin never pushes apart, so two UAVs on a late radio hover side by side rather than being
/// driven into poles. Two UAVs at one point part along their relative velocity, or +x when
/// they share it. The yaw rate passes unchanged.
///
/// It runs before the geofence, which has the last word: the fence may cut the escape, but
/// the other UAV's own filter still moves it away.
class SeparationFilter {
 public:
  struct Params {
    double separation_m = 5.0;        ///< Desired distance between body centres.
    double horizon_s = 2.0;           ///< Time over which a gap may close to separation_m.
    double influence_m = 15.0;        ///< Neighbours farther than this are ignored.
    double escape_speed_m_s = 1.0;    ///< Most a command is turned into moving apart.
    double sidestep_speed_m_s = 0.5;  ///< Veer to the right when meeting head-on.
    double max_report_age_s = 3.0;    ///< Older reports are not extrapolated past this age.
    /// Gap kept per second of a report's age (up to max_report_age_s) before closing on it.
    double stale_margin_m_s = 1.0;
  };

  struct Result {
    VelocityCommand command;
    bool acted = false;
    int nearest_id = -1;            ///< The neighbour nearest now, -1 when none in influence.
    double nearest_distance_m = 0;  ///< From the nearest point of its path since its report.
  };

  /// Throws std::invalid_argument when a parameter is not positive or not finite (
  /// stale_margin_m_s may be 0), or influence_m is not greater than separation_m.
  explicit SeparationFilter(const Params& params);

  const Params& params() const { return params_; }

  /// The command with every neighbour's constraint applied, in order of distance (nearest
  /// last, so it has the last word). Throws std::invalid_argument on a non-finite input.
  Result Filter(const UavState& own, double time_s, const VelocityCommand& command,
                const std::vector<Neighbour>& neighbours) const;

 private:
  Params params_;
};

}  // namespace talon::control
