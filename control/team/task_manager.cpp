#include "control/team/task_manager.hpp"

#include <algorithm>
#include <cmath>

#include "control/common/require.hpp"
#include "control/team/arena_partition.hpp"

namespace talon::control {
namespace {

std::vector<ConvexPolygon> FirstPartition(const ConvexPolygon& area,
                                          const Eigen::Vector2d& lane_direction_W,
                                          const std::vector<Eigen::Vector2d>& starts_W) {
  const int count = static_cast<int>(starts_W.size());
  const std::vector<Eigen::Vector2d> sites_W = StripSites(area, lane_direction_W, count);
  const std::vector<ConvexPolygon> cells = EqualAreaCells(area, sites_W);
  const std::vector<int> site_of_uav = AssignSites(starts_W, sites_W);
  std::vector<ConvexPolygon> by_uav;
  by_uav.reserve(cells.size());
  for (int k = 0; k < count; ++k)
    by_uav.push_back(cells[site_of_uav[k]]);
  return by_uav;
}

// Checked before the coverage grid is built from them, so a bad cell size is reported as
// the parameter it is.
const TaskManager::Params& Validated(const TaskManager::Params& params) {
  params.Validate();
  return params;
}

}  // namespace

void TaskManager::Params::Validate() const {
  const auto positive = [](double value, const char* name) {
    TALON_CONTROL_REQUIRE(std::isfinite(value) && value > 0.0,
                          name << " must be finite and > 0, got " << value);
  };
  const auto not_negative = [](double value, const char* name) {
    TALON_CONTROL_REQUIRE(std::isfinite(value) && value >= 0.0,
                          name << " must be finite and >= 0, got " << value);
  };
  positive(silence_timeout_s, "silence_timeout_s");
  not_negative(silence_gaps, "silence_gaps");
  positive(claim_radius_m, "claim_radius_m");
  positive(popped_radius_m, "popped_radius_m");
  positive(coverage_cell_m, "coverage_cell_m");
  positive(coverage_reach_m, "coverage_reach_m");
  not_negative(min_handover_area_m2, "min_handover_area_m2");
  not_negative(min_help_distance_m, "min_help_distance_m");
}

TaskManager::TaskManager(const ConvexPolygon& search_area, const Eigen::Vector2d& lane_direction_W,
                         const std::vector<Eigen::Vector2d>& starts_W, const Params& params)
    : params_(Validated(params)),
      search_area_(search_area),
      coverage_(search_area, params.coverage_cell_m, params.coverage_reach_m) {
  TALON_CONTROL_REQUIRE(!starts_W.empty(), "a team needs at least one UAV");
  initial_cells_ = FirstPartition(search_area, lane_direction_W, starts_W);
  for (std::size_t k = 0; k < starts_W.size(); ++k) {
    Member member{.p_W = starts_W[k], .queue = {}, .kept_W = {}, .claim = {}};
    member.queue.push_back(NewAssignment(initial_cells_[k]));
    members_.push_back(std::move(member));
  }
}

Assignment TaskManager::NewAssignment(const ConvexPolygon& area) {
  return Assignment{next_assignment_id_++, area};
}

bool TaskManager::alive(int uav_id) const {
  return uav_id >= 0 && uav_id < static_cast<int>(members_.size()) && members_[uav_id].alive;
}

bool TaskManager::NearOneOf(const std::vector<Eigen::Vector3d>& balloons_W,
                            const Eigen::Vector3d& p_W) const {
  for (const Eigen::Vector3d& balloon_W : balloons_W) {
    if ((balloon_W - p_W).norm() <= params_.popped_radius_m) return true;
  }
  return false;
}

bool TaskManager::NearPopped(const Eigen::Vector3d& p_W) const {
  return NearOneOf(popped_W_, p_W);
}

void TaskManager::Receive(const UavReport& report, double received_s) {
  if (report.uav_id < 0 || report.uav_id >= static_cast<int>(members_.size())) return;
  Member& member = members_[report.uav_id];
  if (member.failed_for_good || (member.heard && report.time_s < member.last_report_s)) return;
  if (member.heard) {
    // A slow average: one long gap must not stretch the timeout that would catch the next.
    const double gap_s = std::max(received_s - member.last_arrival_s, 0.0);
    member.mean_arrival_gap_s =
        member.mean_arrival_gap_s == 0.0 ? gap_s : 0.9 * member.mean_arrival_gap_s + 0.1 * gap_s;
  }
  member.heard = true;
  member.last_report_s = report.time_s;
  member.last_arrival_s = received_s;
  if (!member.alive && report.healthy) {
    member.alive = true;
    ++counters_.rejoins;
    // Where it is now, not where it was last heard: the help is split from there.
    member.p_W = report.p_W.head<2>();
    member.queue.push_back(NextForIdle(report.uav_id));
  }
  if (!member.alive) return;
  member.p_W = report.p_W.head<2>();
  for (const Eigen::Vector3d& popped : report.popped_W) {
    if (!NearPopped(popped)) popped_W_.push_back(popped);
  }
  for (const Eigen::Vector3d& sighted : report.sighted_W) {
    if (!NearOneOf(sighted_W_, sighted)) sighted_W_.push_back(sighted);
  }
  if (!report.healthy) {
    member.failed_for_good = true;
    Fail(report.uav_id);
    return;
  }
  if (report.searching) coverage_.MarkSeenFrom(member.p_W);
  if (!member.queue.empty() && report.area_done_id == member.queue.front().id) {
    PopFront(member);
    if (member.queue.empty()) member.queue.push_back(NextForIdle(report.uav_id));
  }
  if (!report.claim) {
    member.claim.reset();
  } else if (member.claim && member.claim->seq == report.claim->seq) {
    // The same claim, its balloon seen better as the UAV closes in.
    if (member.claim->granted) member.claim->p_W_target = report.claim->p_W_target;
  } else {
    Decide(member, report.uav_id, *report.claim);
  }
}

void TaskManager::PopFront(Member& member) {
  member.queue.pop_front();
  member.kept_W.clear();
}

Assignment TaskManager::NextForIdle(int uav_id) {
  Member& idle = members_[uav_id];
  // Whole areas waiting in someone's queue (handed over, not started) go first: taking one
  // costs its owner nothing.
  for (Member& other : members_) {
    if (&other == &idle || !other.alive || other.queue.size() < 2) continue;
    Assignment waiting = std::move(other.queue.back());
    other.queue.pop_back();
    ++counters_.helps;
    return waiting;
  }
  std::optional<ConvexPolygon> best;
  Member* owner = nullptr;
  for (Member& other : members_) {
    if (&other == &idle || !other.alive || other.queue.empty() ||
        help_ids_.count(other.queue.front().id) > 0 ||
        (other.p_W - idle.p_W).norm() < params_.min_help_distance_m) {
      continue;
    }
    std::optional<ConvexPolygon> rest =
        coverage_.UncoveredHull(other.queue.front().area, params_.min_handover_area_m2);
    // What earlier helpers took is theirs, though still uncovered: they have only begun it.
    for (const HalfPlane& kept : other.kept_W) {
      if (rest) rest = rest->Clip(kept);
    }
    if (rest && rest->Area_m2() >= params_.min_handover_area_m2 &&
        (!best || rest->Area_m2() > best->Area_m2())) {
      best = std::move(rest);
      owner = &other;
    }
  }
  if (best) {
    const std::vector<std::optional<ConvexPolygon>> halves =
        VoronoiCells(*best, {owner->p_W, idle.p_W});
    const Eigen::Vector2d owner_to_idle_W = idle.p_W - owner->p_W;
    if (halves[1] && halves[1]->Area_m2() >= params_.min_handover_area_m2 &&
        owner_to_idle_W.norm() > 1e-9) {
      // The bisector, the owner's side inside: the same line VoronoiCells cut along.
      owner->kept_W.push_back(HalfPlane::Through(0.5 * (owner->p_W + idle.p_W), owner_to_idle_W));
      ++counters_.helps;
      const Assignment help = NewAssignment(*halves[1]);
      help_ids_.insert(help.id);
      return help;
    }
  }
  return NewAssignment(initial_cells_[uav_id]);
}

void TaskManager::Decide(Member& member, int uav_id, const ClaimRequest& request) {
  bool taken = NearPopped(request.p_W_target);
  for (std::size_t other = 0; other < members_.size() && !taken; ++other) {
    const Member& holder = members_[other];
    if (static_cast<int>(other) == uav_id || !holder.alive || !holder.claim ||
        !holder.claim->granted) {
      continue;
    }
    taken = (holder.claim->p_W_target - request.p_W_target).norm() <= params_.claim_radius_m;
  }
  member.claim = ClaimDecision{uav_id, request.seq, !taken, request.p_W_target};
  ++(taken ? counters_.claims_refused : counters_.claims_granted);
}

void TaskManager::Update(double time_s) {
  for (std::size_t k = 0; k < members_.size(); ++k) {
    const Member& member = members_[k];
    // Silence counts from the start too: a UAV never heard from has failed as surely.
    if (member.alive && time_s - member.last_arrival_s > SilenceTimeout_s(member)) {
      Fail(static_cast<int>(k));
    }
  }
}

double TaskManager::SilenceTimeout_s(const Member& member) const {
  return std::max(params_.silence_timeout_s, params_.silence_gaps * member.mean_arrival_gap_s);
}

void TaskManager::Fail(int uav_id) {
  Member& failed = members_[uav_id];
  failed.alive = false;
  failed.claim.reset();
  ++counters_.failures_detected;
  std::vector<int> heirs;
  std::vector<Eigen::Vector2d> heirs_W;
  for (std::size_t k = 0; k < members_.size(); ++k) {
    if (members_[k].alive) {
      heirs.push_back(static_cast<int>(k));
      heirs_W.push_back(members_[k].p_W);
    }
  }
  std::vector<ConvexPolygon> left;
  for (std::size_t q = 0; q < failed.queue.size(); ++q) {
    const ConvexPolygon& area = failed.queue[q].area;
    // The area it was sweeping is partly done; what waited in its queue is not.
    if (q > 0) {
      left.push_back(area);
    } else if (auto hull = coverage_.UncoveredHull(area, params_.min_handover_area_m2)) {
      left.push_back(*hull);
    }
  }
  failed.queue.clear();
  failed.kept_W.clear();
  if (heirs.empty()) return;
  for (const ConvexPolygon& area : left) {
    const std::vector<std::optional<ConvexPolygon>> pieces = VoronoiCells(area, heirs_W);
    for (std::size_t h = 0; h < heirs.size(); ++h) {
      if (!pieces[h] || pieces[h]->Area_m2() < params_.min_handover_area_m2) continue;
      Member& heir = members_[heirs[h]];
      // After the area it is sweeping: a half-swept pattern abandoned is swept twice.
      heir.queue.insert(heir.queue.begin() + (heir.queue.empty() ? 0 : 1),
                        NewAssignment(*pieces[h]));
      ++counters_.handovers;
    }
  }
}

TeamState TaskManager::State(double time_s) const {
  TeamState state;
  state.time_s = time_s;
  for (std::size_t k = 0; k < members_.size(); ++k) {
    const Member& member = members_[k];
    MemberStatus status{.uav_id = static_cast<int>(k), .alive = member.alive, .assignment = {}};
    if (member.alive && !member.queue.empty()) status.assignment = member.queue.front();
    state.members.push_back(std::move(status));
    if (member.alive && member.claim) state.claims.push_back(*member.claim);
  }
  state.popped_W = popped_W_;
  state.sighted_W = sighted_W_;
  state.claim_radius_m = params_.claim_radius_m;
  return state;
}

}  // namespace talon::control
