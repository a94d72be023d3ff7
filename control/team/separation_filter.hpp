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
};

/// Keeps UAVs apart by filtering each one's velocity command, reciprocally: every UAV runs the
/// same filter and takes half of the avoidance, as reciprocal velocity obstacles do.
///
/// For a neighbour at distance d (along unit u from it to us, positions extrapolated to now
/// with the neighbour's reported velocity), our closing speed toward it, c = -u . v_cmd, is
/// capped at 0.5 * (d - separation_m) / horizon_s + the neighbour's share: its own speed away
/// from us counts for it (an approaching neighbour is not charged to us: closing is its own
/// half to give up). Inside separation_m the cap is negative: the command moves us
/// apart at up to escape_speed_m_s. The excess is removed along u only, so the command keeps
/// its motion across the line between the two. When the cap took more than half of a
/// command's speed head-on (the command was closing and more than half its speed was
/// removed), both veer right (seen from above) of the line toward the other by
/// sidestep_speed_m_s, the same rule for everyone, so two UAVs meeting head-on pass each other
/// instead of stopping; the veer is perpendicular to u, so it closes nothing. Distance is 3D,
/// and so is u: a neighbour overhead pushes straight down. Reports are extrapolated by
/// min(age, max_report_age_s) (a report from the future by none). Two UAVs at one point part
/// along their relative velocity, or +x when they share it. The yaw rate passes unchanged.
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
  };

  struct Result {
    VelocityCommand command;
    bool acted = false;
    int nearest_id = -1;            ///< The neighbour nearest now, -1 when none in influence.
    double nearest_distance_m = 0;  ///< Its distance after extrapolation.
  };

  /// Throws std::invalid_argument when a parameter is not positive or not finite, or
  /// influence_m is not greater than separation_m.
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
