#pragma once

#include <Eigen/Core>
#include <optional>
#include <variant>
#include <vector>

#include "control/geometry/convex_polygon.hpp"

namespace talon::control {

/// What a UAV asks the task manager for: the balloon it means to chase, by where it believes
/// the balloon is (UAVs number their beliefs each their own way; a place is what they share).
/// seq grows with every new claim of one UAV, so a decision names the claim it answers.
struct ClaimRequest {
  int seq = 0;
  Eigen::Vector3d p_W_target = Eigen::Vector3d::Zero();
};

/// A UAV's report, sent at a fixed rate to the task manager and the other UAVs. Every report
/// carries the UAV's whole state (not changes), so a lost one costs nothing but its age.
struct UavReport {
  int uav_id = 0;
  double time_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  bool healthy = true;     ///< False once the UAV knows it cannot go on (motors, power).
  bool searching = false;  ///< Flying its search pattern now: what it passes over is covered.
  /// Its tree has finished: it flies no more manoeuvres (landed, or holding where it stopped).
  bool mission_over = false;
  int area_done_id = -1;  ///< The latest assignment it has swept to the end, -1 for none.
  std::optional<ClaimRequest> claim;      ///< The claim it holds or asks for; none releases it.
  std::vector<Eigen::Vector3d> popped_W;  ///< Balloons it believes popped.
  /// Balloons it believes in and not popped. A pole stands at each, whether or not the
  /// balloon has since been popped by a UAV that failed before it could say so.
  std::vector<Eigen::Vector3d> sighted_W;
};

/// An area to search: ids grow over the mission, so a UAV can tell a new one from one it swept.
struct Assignment {
  int id = -1;
  ConvexPolygon area;
};

/// The task manager's answer to a claim.
struct ClaimDecision {
  int uav_id = 0;
  int seq = 0;
  bool granted = false;
  Eigen::Vector3d p_W_target = Eigen::Vector3d::Zero();
};

struct MemberStatus {
  int uav_id = 0;
  bool alive = true;
  std::optional<Assignment> assignment;  ///< What it should search now.
};

/// What the task manager broadcasts at its rate: the team as it knows it.
struct TeamState {
  double time_s = 0.0;
  std::vector<MemberStatus> members;
  /// The latest decision on each live member's latest claim: granted claims are held, so
  /// every other UAV keeps off those balloons.
  std::vector<ClaimDecision> claims;
  std::vector<Eigen::Vector3d> popped_W;  ///< Every balloon some UAV believes popped.
  /// Every balloon some UAV has reported seeing, popped or not: poles to keep clear of.
  std::vector<Eigen::Vector3d> sighted_W;
  /// Beliefs closer than this to a claim are the claimed balloon: UAVs keep off them.
  double claim_radius_m = 8.0;
};

using TeamMessage = std::variant<UavReport, TeamState>;

}  // namespace talon::control
