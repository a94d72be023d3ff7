#pragma once

#include <map>
#include <optional>
#include <vector>

#include "control/team/separation_filter.hpp"
#include "control/team/team_messages.hpp"
#include "nodes/team/team_link.hpp"

namespace talon::nodes {

/// A UAV's side of the team: what it last heard from the task manager and the other UAVs,
/// the claim it holds or asks for, and the areas it has swept. The mission runtime owns one
/// per UAV flying in a team and lends it to the leaves through MissionContext::team().
class TeamMember {
 public:
  struct Params {
    double report_period_s = 0.2;
    /// A UAV not heard from for this long is no neighbour. One that fell says so (its last
    /// report is unhealthy); one whose radio is lost or late flies on: keep away from where it
    /// was told to be (the separation filter extrapolates, then holds, its last report).
    double neighbour_timeout_s = 10.0;
    /// The manager not heard from for this long (its state this old, or none since the
    /// start), the UAV goes on alone (AloneAssignment).
    double manager_silence_s = 5.0;
    /// A balloon believed within this of a lower-numbered UAV's cell of the plan is that UAV's
    /// to take unanswered (it may reach this far into this UAV's cell), never this one's. Two
    /// UAVs' beliefs of one balloon differ by their navigation and range errors, so a balloon
    /// near a shared edge can look inside both cells, and both would chase it with the radio
    /// gone; they still may when the two beliefs are further apart than this. Near a corner
    /// of the other cell the band is wider (the distance is to the nearest edge's line).
    /// 0: the edge itself decides.
    double shared_edge_m = 2.0;
    /// Throws std::invalid_argument naming the field unless every time is positive and finite
    /// and shared_edge_m is finite and not negative.
    void Validate() const;
  };
  /// What every UAV knows before the flight: the team's first partition (the manager's, worked
  /// out the same way from the starts and the search area) and the search area itself.
  struct Plan {
    std::optional<control::ConvexPolygon> own_cell;
    std::optional<control::ConvexPolygon> search_area;
    /// Every UAV's cell of the first partition, by UAV id (own_cell among them), for the
    /// shared edges (Params::shared_edge_m). Empty: only its own cell is known.
    std::vector<control::ConvexPolygon> cells;
  };
  enum class ClaimStatus { kNone, kPending, kGranted, kRefused };

  /// Throws std::invalid_argument as Params::Validate does.
  TeamMember(int uav_id, TeamLink& link, const Params& params, Plan plan = {});

  int uav_id() const { return uav_id_; }

  /// Takes in every message that has arrived: the manager's latest state, the others' reports.
  void Receive();
  /// The same at received_s, also learning how late the manager's states arrive and how far
  /// apart (ClaimRoundTrip_s).
  void Receive(double received_s);
  /// How long the answer to a claim asked now takes, as the radio has behaved: the wait for the
  /// next report, the way there and back (the manager's states' delay on arrival, taken as
  /// the same each way), and the gap between the states arriving. 0 before any state came
  /// through Receive(received_s). A lossy radio stretches the gap, a late one the delay.
  double ClaimRoundTrip_s() const;
  /// Sends report (the vehicle's fields filled by the caller) with this member's claim and
  /// swept area added, when a report is due at time_s.
  void ReportIfDue(double time_s, control::UavReport report);

  /// The area to search now: the manager's latest assignment, unless this UAV has already
  /// swept it (the manager's next one is on its way). nullopt before the manager is heard.
  std::optional<control::Assignment> assignment() const;
  /// With the manager silent at time_s (ManagerSilent), the area it last gave this UAV, or
  /// without one its own cell of the plan: where no teammate was sent (as far as this UAV
  /// knows), so where it stands to engage. nullptr when the manager is heard or there is
  /// neither; valid until the next Receive.
  const control::ConvexPolygon* AloneCell(double time_s) const;
  /// Whether the manager has been silent for manager_silence_s at time_s.
  bool ManagerSilent(double time_s) const;
  /// Whether the manager's latest state counts this UAV failed (its reports lost for a
  /// while): it gives it no area until it hears from it again.
  bool CountedFailed() const;
  /// The area to search alone, the manager silent or counting this UAV failed: its own cell
  /// of the plan (unless the manager once gave it an area, which stood for it), then the whole
  /// search area when sweep_arena (a teammate may have failed unseen, but with no radio nothing
  /// keeps the UAVs apart) or else its own cell again, and so on. Ids are negative,
  /// kFirstAloneAreaId down. nullopt without a plan.
  std::optional<control::Assignment> AloneAssignment(bool sweep_arena) const;
  static constexpr int kFirstAloneAreaId = -2;
  /// An area's sweep is done: the manager's (reported to it) or one swept alone.
  void MarkAreaSwept(int assignment_id);

  /// Asks for the balloon believed at p_W_target; any earlier claim is replaced.
  void Claim(int target_id, const Eigen::Vector3d& p_W_target);
  /// The balloon moved in this UAV's belief: the claim follows it.
  void UpdateClaimedPosition(const Eigen::Vector3d& p_W_target);
  void Release();
  ClaimStatus claim_status() const;
  std::optional<int> claimed_target() const;

  /// True when another live UAV holds a granted claim within the manager's claim radius of p_W.
  bool ClaimedByOther(const Eigen::Vector3d& p_W) const;
  /// Whether this UAV may take the balloon at p_W though the manager has not answered its
  /// claim (its radio lossy, late or gone): the balloon lies inside the area the manager last
  /// gave this UAV, or in its own cell of the plan as the shared edges allow
  /// (Params::shared_edge_m), and in no area the manager last gave another UAV out of that
  /// UAV's own cell (lent to it as a helper); no other UAV's claim this UAV has heard of, from the
  /// manager or in the others' own reports, granted or asked, lies within the claim radius of it;
  /// and the team has not said it is popped.
  bool MayTakeUnanswered(const Eigen::Vector3d& p_W) const;
  /// Every balloon the team believes popped, as the manager last said.
  std::vector<Eigen::Vector3d> TeamPopped_W() const;
  /// Every balloon the team has seen, popped or not, as the manager last said.
  std::vector<Eigen::Vector3d> TeamSighted_W() const;
  /// How far apart two UAVs' beliefs may be and still be one balloon, as the manager says.
  double claim_radius_m() const;
  /// The other UAVs flying, from their latest reports, for separation.
  std::vector<control::Neighbour> Neighbours(double time_s) const;
  bool heard_manager() const { return state_.has_value(); }

 private:
  struct OwnClaim {
    int target_id = 0;
    int seq = 0;
    Eigen::Vector3d p_W_target = Eigen::Vector3d::Zero();
  };

  int uav_id_;
  TeamLink& link_;
  Params params_;
  std::optional<control::TeamState> state_;
  std::map<int, control::UavReport> peers_;
  std::optional<OwnClaim> claim_;
  int next_claim_seq_ = 1;
  Plan plan_;
  int area_done_id_ = -1;
  int alone_areas_swept_ = 0;
  double next_report_s_ = -1.0;
  double state_delay_s_ = 0.0;
  double state_gap_s_ = 0.0;
  double last_state_arrival_s_ = -1.0;
  bool ever_assigned_ = false;  ///< The manager has given this UAV an area at least once.

  /// The own-cell part of MayTakeUnanswered.
  bool OwnCellHolds(const Eigen::Vector2d& p_W) const;
  /// p_W lies in an area the manager last gave another UAV out of that UAV's own cell, later
  /// than any area it gave this one there.
  bool LentToAnother(const Eigen::Vector2d& p_W) const;
  /// This UAV's assignment in the manager's last state, swept or not; nullptr without one.
  const control::Assignment* OwnAssignment() const;
};

}  // namespace talon::nodes
