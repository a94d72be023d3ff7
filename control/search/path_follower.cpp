#include "control/search/path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/common/require.hpp"
#include "control/frames/attitude.hpp"

namespace talon::control {
namespace {

// Holding the path's height: gain and rate limit of the proportional term.
constexpr double kHeightGain_1_s = 0.8;
constexpr double kMaxHeightRate_m_s = 1.0;

// Below this horizontal speed the heading of the command is noise; hold the last one.
constexpr double kMinSpeedForHeading_m_s = 0.1;
// A part of a segment shorter than this is as good as flown.
constexpr double kFinishedSlack_m = 1e-3;

// Trapezoidal (or triangular) time over length_m from v_in to v_out.
double SegmentTime_s(double length_m, double v_in, double v_out, double v_max, double accel) {
  const double v_peak =
      std::min(v_max, std::sqrt(accel * length_m + 0.5 * (v_in * v_in + v_out * v_out)));
  const double ramp_m = (2.0 * v_peak * v_peak - v_in * v_in - v_out * v_out) / (2.0 * accel);
  const double cruise_m = std::max(0.0, length_m - ramp_m);
  return (v_peak - v_in) / accel + (v_peak - v_out) / accel + cruise_m / v_peak;
}

}  // namespace

PathFollower::PathFollower(Path path, const Params& params)
    : path_(std::move(path)), params_(params) {
  path_.Validate();
  TALON_CONTROL_REQUIRE(std::isfinite(params_.speed_max_m_s) && params_.speed_max_m_s > 0.0,
                        "speed_max_m_s must be positive, got " << params_.speed_max_m_s);
  TALON_CONTROL_REQUIRE(std::isfinite(params_.accel_max_m_s2) && params_.accel_max_m_s2 > 0.0,
                        "accel_max_m_s2 must be positive, got " << params_.accel_max_m_s2);
  TALON_CONTROL_REQUIRE(
      std::isfinite(params_.waypoint_tolerance_m) && params_.waypoint_tolerance_m > 0.0,
      "waypoint_tolerance_m must be positive, got " << params_.waypoint_tolerance_m);
  TALON_CONTROL_REQUIRE(
      std::isfinite(params_.on_path_tolerance_m) && params_.on_path_tolerance_m > 0.0,
      "on_path_tolerance_m must be positive, got " << params_.on_path_tolerance_m);
  TALON_CONTROL_REQUIRE(std::isfinite(params_.seen_ahead_m) && params_.seen_ahead_m >= 0.0,
                        "seen_ahead_m must be >= 0, got " << params_.seen_ahead_m);
  TALON_CONTROL_REQUIRE(std::isfinite(params_.seen_from_m) && params_.seen_from_m >= 0.0,
                        "seen_from_m must be >= 0, got " << params_.seen_from_m);
  params_.yaw.Validate();
  waypoint_speed_m_s_ = WaypointSpeeds_m_s(path_, params_);
  flown_m_.assign(static_cast<size_t>(path_.SegmentCount()), 0.0);
  p_W_rejoin_ = path_.p_W.front();
}

std::vector<double> PathFollower::WaypointSpeeds_m_s(const Path& path, const Params& params) {
  const size_t n = path.p_W.size();
  std::vector<double> speed(n, params.speed_max_m_s);
  speed.front() = 0.0;
  speed.back() = 0.0;
  for (size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector3d in = (path.p_W[i] - path.p_W[i - 1]).normalized();
    const Eigen::Vector3d out = (path.p_W[i + 1] - path.p_W[i]).normalized();
    // The velocity jump at a corner, 2 v sin(turn / 2), is rounded off by the slew limit;
    // cos(turn) keeps it small and stops the vehicle for turns of 90 degrees or more.
    speed[i] = params.speed_max_m_s * std::max(0.0, in.dot(out));
  }
  const double a = params.accel_max_m_s2;
  for (size_t i = n - 1; i-- > 0;) {
    const double length_m = (path.p_W[i + 1] - path.p_W[i]).norm();
    speed[i] = std::min(speed[i], std::sqrt(speed[i + 1] * speed[i + 1] + 2.0 * a * length_m));
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    const double length_m = (path.p_W[i + 1] - path.p_W[i]).norm();
    speed[i + 1] = std::min(speed[i + 1], std::sqrt(speed[i] * speed[i] + 2.0 * a * length_m));
  }
  return speed;
}

double PathFollower::ExpectedDuration_s(const Path& path, const Params& params) {
  const PathFollower validated(path, params);  // same checks as flying it
  const std::vector<double> speed = WaypointSpeeds_m_s(path, params);
  double total_s = 0.0;
  for (int i = 0; i < path.SegmentCount(); ++i) {
    const auto k = static_cast<size_t>(i);
    total_s += SegmentTime_s(path.SegmentLength_m(i), speed[k], speed[k + 1], params.speed_max_m_s,
                             params.accel_max_m_s2);
  }
  return total_s;
}

double PathFollower::FlownFraction() const {
  double flown_m = 0.0;
  for (double f : flown_m_)
    flown_m += f;
  return flown_m / path_.Length_m();
}

void PathFollower::UpdateProgress(const Eigen::Vector3d& p_WB) {
  const auto k = static_cast<size_t>(segment_);
  const Eigen::Vector3d a = path_.p_W[k];
  const double length_m = path_.SegmentLength_m(segment_);
  const Eigen::Vector3d along = (path_.p_W[k + 1] - a) / length_m;
  const double t_m = std::clamp((p_WB - a).dot(along), 0.0, length_m);
  const double cross_m = (p_WB - (a + t_m * along)).head<2>().norm();
  if (cross_m <= params_.on_path_tolerance_m) flown_m_[k] = std::max(flown_m_[k], t_m);
}

void PathFollower::AdvanceFrom(const Eigen::Vector3d& p_WB) {
  flown_m_[static_cast<size_t>(segment_)] = path_.SegmentLength_m(segment_);
  const int next = segment_ + 1;
  if (next < path_.SegmentCount() &&
      flown_m_[static_cast<size_t>(next)] + kFinishedSlack_m < path_.SegmentLength_m(next)) {
    segment_ = next;
    joined_m_ = flown_m_[static_cast<size_t>(next)];
    return;
  }
  // The next segment was flown before (or there is none): find what is left.
  UavState here;
  here.p_WB = p_WB;
  here.v_WB = v_WB_previous_;
  ResumeFrom(here);
}

void PathFollower::ResumeFrom(const UavState& state) {
  TALON_CONTROL_REQUIRE(state.p_WB.allFinite() && state.v_WB.allFinite(),
                        "state position and velocity must be finite");
  if (finished_) return;
  if (const auto k = static_cast<size_t>(segment_);
      !rejoining_ && flown_m_[k] - joined_m_ >= params_.seen_from_m) {
    flown_m_[k] = std::min(path_.SegmentLength_m(segment_), flown_m_[k] + params_.seen_ahead_m);
  }
  double best_m = std::numeric_limits<double>::infinity();
  int best_segment = -1;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  for (int i = 0; i < path_.SegmentCount(); ++i) {
    const auto k = static_cast<size_t>(i);
    const double length_m = path_.SegmentLength_m(i);
    if (flown_m_[k] + kFinishedSlack_m >= length_m) continue;
    const Eigen::Vector3d entry =
        path_.p_W[k] + (path_.p_W[k + 1] - path_.p_W[k]) * (flown_m_[k] / length_m);
    const double distance_m = (entry - state.p_WB).norm();
    if (distance_m < best_m) {
      best_m = distance_m;
      best_segment = i;
      best_point = entry;
    }
  }
  // Slew from what the vehicle is doing now, not from a command given before it left.
  v_WB_previous_ = state.v_WB;
  if (v_WB_previous_.norm() > params_.speed_max_m_s) {
    v_WB_previous_ *= params_.speed_max_m_s / v_WB_previous_.norm();
  }
  if (best_segment < 0) {
    finished_ = true;
    return;
  }
  segment_ = best_segment;
  rejoining_ = true;
  p_W_rejoin_ = best_point;
}

PathFollower::Output PathFollower::Step(const UavState& state, double dt_s) {
  TALON_CONTROL_REQUIRE(std::isfinite(dt_s) && dt_s > 0.0, "dt_s must be positive, got " << dt_s);
  TALON_CONTROL_REQUIRE(
      state.p_WB.allFinite() && state.v_WB.allFinite() && state.R_WB.matrix().allFinite(),
      "state must be finite");
  Output out;
  const double yaw_WB_rad = Attitude::YawOf(state.R_WB);
  if (!finished_) {
    // Arrival and progress are horizontal: height is held on its own, and a vehicle kept
    // above its path (climbing over a pole) must still be able to reach the next waypoint.
    if (rejoining_ && (p_W_rejoin_ - state.p_WB).head<2>().norm() <= params_.waypoint_tolerance_m) {
      rejoining_ = false;
      joined_m_ = flown_m_[static_cast<size_t>(segment_)];
    }
    if (!rejoining_) {
      UpdateProgress(state.p_WB);
      const Eigen::Vector3d& end = path_.p_W[static_cast<size_t>(segment_) + 1];
      if ((end - state.p_WB).head<2>().norm() <= params_.waypoint_tolerance_m) {
        AdvanceFrom(state.p_WB);
      }
    }
  }
  out.flown_fraction = FlownFraction();
  if (finished_) {
    // A finished search comes to rest where it is, still within the acceleration limit.
    out.finished = true;
    out.p_W_target = state.p_WB;
    const double speed = v_WB_previous_.norm();
    const double change_max = params_.accel_max_m_s2 * dt_s;
    v_WB_previous_ = speed > change_max
                         ? Eigen::Vector3d(v_WB_previous_ * (1.0 - change_max / speed))
                         : Eigen::Vector3d::Zero();
    out.command.v_WB = v_WB_previous_;
    return out;
  }

  const auto k = static_cast<size_t>(segment_);
  out.segment = segment_;
  out.rejoining = rejoining_;
  out.p_W_target = rejoining_ ? p_W_rejoin_ : path_.p_W[k + 1];
  const double v_exit = rejoining_ ? 0.0 : waypoint_speed_m_s_[k + 1];
  const Eigen::Vector3d to_target = out.p_W_target - state.p_WB;
  const double distance_m = to_target.head<2>().norm();
  const double speed =
      std::min(params_.speed_max_m_s,
               std::sqrt(v_exit * v_exit + 2.0 * params_.accel_max_m_s2 * distance_m));
  Eigen::Vector3d v_desired = Eigen::Vector3d::Zero();
  if (distance_m > 1e-9) v_desired.head<2>() = to_target.head<2>() * (speed / distance_m);
  // The path's height has its own proportional term: heading for a point far along a lane the
  // line of sight barely climbs, and a lost metre of height (a gust, a climb over a pole)
  // would take the whole lane to win back.
  v_desired.z() =
      std::clamp(kHeightGain_1_s * to_target.z(), -kMaxHeightRate_m_s, kMaxHeightRate_m_s);
  Eigen::Vector3d change = v_desired - v_WB_previous_;
  const double change_max = params_.accel_max_m_s2 * dt_s;
  if (change.norm() > change_max) change *= change_max / change.norm();
  out.command.v_WB = v_WB_previous_ + change;
  v_WB_previous_ = out.command.v_WB;

  if (std::hypot(v_desired.x(), v_desired.y()) > kMinSpeedForHeading_m_s) {
    yaw_desired_rad_ = std::atan2(v_desired.y(), v_desired.x());
    have_yaw_desired_ = true;
  }
  out.command.yaw_rate_rad_s =
      have_yaw_desired_ ? params_.yaw.Command(yaw_WB_rad, yaw_desired_rad_) : 0.0;
  return out;
}

}  // namespace talon::control
