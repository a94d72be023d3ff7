#pragma once

#include <Eigen/Core>
#include <vector>

#include "control/common/uav_state.hpp"
#include "control/common/velocity_command.hpp"
#include "control/guidance/yaw_controller.hpp"
#include "control/search/path.hpp"

namespace talon::control {

/// Flies a Path on velocity commands. Each tick it heads for its target point at
/// min(speed_max, sqrt(v_exit^2 + 2 * accel_max * distance)), so it arrives at the speed
/// the corner allows (cos of the turn angle times speed_max, zero at the end), and slews the
/// command by at most accel_max * dt from the previous one. It faces along its velocity, so
/// the forward camera looks down the lane.
///
/// It keeps, per segment, how far along it has been flown (on the segment within
/// on_path_tolerance_m). After an interruption (an interception, a revisit), ResumeFrom()
/// counts the seen_ahead_m of the segment it was flying past the point reached as flown, once
/// it had flown seen_from_m of that segment facing along it (the forward camera saw that
/// stretch across the whole swath before the vehicle left), then picks the nearest unfinished
/// part, by the point where it starts, so nothing unseen is skipped; at the path's end it goes
/// back for whatever is left. FlownFraction() is the covered share of the path, which with
/// LawnmowerPattern is the covered share of the area.
class PathFollower {
 public:
  struct Params {
    double speed_max_m_s = 2.0;
    double accel_max_m_s2 = 1.0;
    double waypoint_tolerance_m = 0.2;
    double on_path_tolerance_m = 1.0;
    /// How far ahead along a segment the camera has already covered the whole swath when the
    /// vehicle leaves it: with lanes s apart and a detection range R, sqrt(R^2 - (s/2)^2)
    /// (SearchPlan::seen_ahead_m). 0: only what was flown counts.
    double seen_ahead_m = 0.0;
    /// ... provided it has flown this far along the segment since it joined it: the swath's
    /// edge, s/2 off the lane, comes into a field of view hfov wide only (s/2) / tan(hfov/2)
    /// ahead (SearchPlan::seen_from_m). Before that, a turn or a rejoin had the camera
    /// elsewhere.
    double seen_from_m = 0.0;
    YawController yaw;
  };

  struct Output {
    VelocityCommand command;
    Eigen::Vector3d p_W_target = Eigen::Vector3d::Zero();
    int segment = 0;         ///< Segment being flown or rejoined.
    bool rejoining = false;  ///< Flying to the start of an unfinished part.
    bool finished = false;   ///< Every segment flown; the command is zero.
    double flown_fraction = 0.0;
  };

  /// Starts by flying to the first waypoint. Throws std::invalid_argument on an invalid path
  /// or non-positive limits.
  PathFollower(Path path, const Params& params);

  /// The command for one tick of dt_s. Throws on dt_s <= 0 or NaN in the state.
  Output Step(const UavState& state, double dt_s);

  /// After the vehicle has flown elsewhere: count seen_ahead_m more of the segment it left
  /// (when it was on it, not rejoining, and had flown seen_from_m of it since joining) as
  /// flown, and go to the nearest unfinished part,
  /// slewing from the vehicle's present velocity. Does nothing once finished.
  void ResumeFrom(const UavState& state);

  double FlownFraction() const;
  bool Finished() const { return finished_; }
  const Path& path() const { return path_; }

  /// Time to fly the whole path from rest at its first waypoint, as the follower flies it
  /// (trapezoidal speed per segment between the corner speeds), ignoring the waypoint
  /// tolerance. The expected search time.
  static double ExpectedDuration_s(const Path& path, const Params& params);

 private:
  /// Allowed speed at each waypoint: corner limits, then reachable under accel_max.
  static std::vector<double> WaypointSpeeds_m_s(const Path& path, const Params& params);
  void UpdateProgress(const Eigen::Vector3d& p_WB);
  void AdvanceFrom(const Eigen::Vector3d& p_WB);

  Path path_;
  Params params_;
  std::vector<double> waypoint_speed_m_s_;
  std::vector<double> flown_m_;  ///< Per segment, length flown from its start.
  double joined_m_ = 0.0;        ///< flown_m_ of segment_ when the vehicle joined it.
  int segment_ = 0;
  bool rejoining_ = true;
  bool finished_ = false;
  Eigen::Vector3d p_W_rejoin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB_previous_ = Eigen::Vector3d::Zero();
  double yaw_desired_rad_ = 0.0;
  bool have_yaw_desired_ = false;
};

}  // namespace talon::control
