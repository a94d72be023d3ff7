#pragma once

#include <Eigen/Core>
#include <deque>
#include <optional>
#include <set>
#include <vector>

#include "control/geometry/convex_polygon.hpp"
#include "control/geometry/half_plane.hpp"
#include "control/team/coverage_grid.hpp"
#include "control/team/team_messages.hpp"

namespace talon::control {

/// The team's task manager: it partitions the search area among the UAVs, grants and refuses
/// claims on balloons, keeps the shared list of balloons popped, and hands a failed UAV's
/// unsearched area and its claim to the others. It hears the UAVs only through their reports
/// (Receive) and speaks only through the state it broadcasts (State), so it runs the same
/// whether the messages cross a simulated bus or a radio.
///
/// Partition: Voronoi cells of strip sites across the lanes (StripSites, EqualAreaCells),
/// each UAV taking the cell nearest its start (AssignSites), so every UAV sweeps whole lanes.
/// A UAV that has swept its queue helps the UAV with the most left to search: it takes an
/// area waiting in that UAV's queue, or else the part of the unswept rest of its current area
/// nearer to the helper (a Voronoi split of the two), which the owner sweeps too but reaches
/// later. The owner keeps only its side of that split for the next helper, so two UAVs done
/// at once are never both sent to the same end of one strip; an area lent to a helper is not
/// split again, nor is one whose owner is within min_help_distance_m of the helper (the split
/// would start the two sweeping side by side). With nothing left unswept anywhere, it sweeps
/// its own cell again.
/// Claims: one per UAV; a claim within claim_radius_m of another live UAV's granted claim,
/// or within popped_radius_m of a balloon popped, is refused. Decisions are made in the order
/// reports arrive, so of two UAVs claiming one balloon at once the first heard wins.
/// Failure: a UAV that reports itself unhealthy is failed for good; one silent for longer than
/// its silence timeout is failed until it is heard again. Either way its claim lapses and the
/// uncovered hull of its current area, plus its queued areas, are split by Voronoi among the
/// live UAVs' positions and queued for them. A UAV failed by silence and heard again, healthy
/// (its radio lost or late for a while), rejoins as one done with its area: it helps.
/// Silence is judged on when reports arrive, not when they were sent, so a late radio is not a
/// silent one; and a lossy radio's gaps are long: the timeout is silence_timeout_s or
/// silence_gaps times the member's mean gap between arrivals, whichever is longer (at 90 %
/// loss of 5 Hz reports, a 20 s gap comes once in 40,000 from a live UAV).
class TaskManager {
 public:
  struct Params {
    double silence_timeout_s = 2.0;
    double silence_gaps = 10.0;
    /// Two UAVs' estimates of one balloon seen from 10 m or more differ by up to 5 m or so
    /// (5.3 m seen in a sweep): wider than that. Balloons closer than this to a held one wait
    /// until it is popped or released, which also keeps two UAVs out of each other's way.
    double claim_radius_m = 8.0;
    /// Pops reported this close are one balloon (as WorldModel's team_popped_gate_m).
    double popped_radius_m = 2.5;
    double coverage_cell_m = 2.0;
    double coverage_reach_m = 5.0;       ///< Half the lane spacing.
    double min_handover_area_m2 = 30.0;  ///< Less than this left unsearched is not handed over.
    /// A UAV done helps no owner nearer than this: split between two UAVs side by side, both
    /// halves start at the bisector between them (three of SeparationFilter's 5 m).
    double min_help_distance_m = 15.0;
    /// Throws std::invalid_argument naming the first field that is not finite, or not
    /// positive (silence_gaps, min_handover_area_m2 and min_help_distance_m may be 0).
    void Validate() const;
  };

  struct Counters {
    int claims_granted = 0;
    int claims_refused = 0;
    int handovers = 0;  ///< Areas handed from a failed UAV to another.
    int failures_detected = 0;
    int rejoins = 0;  ///< UAVs failed by silence and heard again.
    int helps = 0;    ///< Areas given to a UAV done with its own, out of another's.
  };

  /// One member per start position (UAV ids are their indices). Throws std::invalid_argument
  /// when there is no UAV or as Params::Validate does.
  TaskManager(const ConvexPolygon& search_area, const Eigen::Vector2d& lane_direction_W,
              const std::vector<Eigen::Vector2d>& starts_W, const Params& params);

  /// A report as it arrives at received_s. Reports older than the member's latest are ignored
  /// (a radio may reorder); reports of members failed for good too.
  void Receive(const UavReport& report, double received_s);
  /// A report arriving the moment it was sent.
  void Receive(const UavReport& report) { Receive(report, report.time_s); }
  /// Detects silent members and hands their work over. Call at the manager's rate.
  void Update(double time_s);
  TeamState State(double time_s) const;

  /// The cells of the first partition, by UAV (for `talon plan` and the trace).
  const std::vector<ConvexPolygon>& initial_cells() const { return initial_cells_; }
  const ConvexPolygon& search_area() const { return search_area_; }
  const Counters& counters() const { return counters_; }
  bool alive(int uav_id) const;

 private:
  struct Member {
    bool alive = true;
    bool failed_for_good = false;  ///< It said it was unhealthy.
    bool heard = false;
    double last_report_s = 0.0;  ///< Sent, by its own stamp.
    double last_arrival_s = 0.0;
    double mean_arrival_gap_s = 0.0;  ///< 0 until two reports have arrived.
    Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
    std::deque<Assignment> queue;
    /// The owner's side of each split of its current area lent to a helper (cleared when the
    /// area is done): the next helper splits only what is left inside them.
    std::vector<HalfPlane> kept_W;
    std::optional<ClaimDecision> claim;
  };

  /// The member's current area is done or gone: the next in its queue stands.
  static void PopFront(Member& member);

  void Fail(int uav_id);
  double SilenceTimeout_s(const Member& member) const;
  void Decide(Member& member, int uav_id, const ClaimRequest& request);
  Assignment NewAssignment(const ConvexPolygon& area);
  /// What a UAV that has swept its queue does next.
  Assignment NextForIdle(int uav_id);
  /// Within popped_radius_m of one of balloons_W: the same balloon.
  bool NearOneOf(const std::vector<Eigen::Vector3d>& balloons_W, const Eigen::Vector3d& p_W) const;
  bool NearPopped(const Eigen::Vector3d& p_W) const;

  Params params_;
  ConvexPolygon search_area_;
  CoverageGrid coverage_;
  std::vector<ConvexPolygon> initial_cells_;
  std::vector<Member> members_;
  std::vector<Eigen::Vector3d> popped_W_;
  std::vector<Eigen::Vector3d> sighted_W_;
  Counters counters_;
  int next_assignment_id_ = 1;
  std::set<int> help_ids_;  ///< Assignments lent to a UAV done, out of another's area.
};

}  // namespace talon::control
