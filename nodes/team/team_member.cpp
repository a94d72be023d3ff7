#include "nodes/team/team_member.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace talon::nodes {

void TeamMember::Params::Validate() const {
  const auto require_positive = [](double value, const char* name) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("TeamMember: ") + name +
                                  " must be positive and finite");
    }
  };
  require_positive(report_period_s, "report_period_s");
  require_positive(neighbour_timeout_s, "neighbour_timeout_s");
  require_positive(manager_silence_s, "manager_silence_s");
  if (!(shared_edge_m >= 0.0) || !std::isfinite(shared_edge_m)) {
    throw std::invalid_argument("TeamMember: shared_edge_m must be finite and >= 0");
  }
}

TeamMember::TeamMember(int uav_id, TeamLink& link, const Params& params, Plan plan)
    : uav_id_(uav_id), link_(link), params_(params), plan_(std::move(plan)) {
  params.Validate();
}

bool TeamMember::ManagerSilent(double time_s) const {
  return time_s - (state_ ? state_->time_s : 0.0) > params_.manager_silence_s;
}

const control::ConvexPolygon* TeamMember::AloneCell(double time_s) const {
  if (!ManagerSilent(time_s)) return nullptr;
  if (const control::Assignment* assignment = OwnAssignment()) return &assignment->area;
  return plan_.own_cell ? &*plan_.own_cell : nullptr;
}

bool TeamMember::CountedFailed() const {
  if (!state_) return false;
  return std::any_of(state_->members.begin(), state_->members.end(),
                     [&](const control::MemberStatus& member) {
                       return member.uav_id == uav_id_ && !member.alive;
                     });
}

std::optional<control::Assignment> TeamMember::AloneAssignment(bool sweep_arena) const {
  const std::optional<control::ConvexPolygon>* area = nullptr;
  if (alone_areas_swept_ == 0 && !ever_assigned_ && plan_.own_cell) {
    area = &plan_.own_cell;
  } else if (sweep_arena && plan_.search_area) {
    area = &plan_.search_area;
  } else if (plan_.own_cell) {
    area = &plan_.own_cell;
  } else {
    return std::nullopt;
  }
  return control::Assignment{kFirstAloneAreaId - alone_areas_swept_, **area};
}

void TeamMember::MarkAreaSwept(int assignment_id) {
  if (assignment_id <= kFirstAloneAreaId) {
    alone_areas_swept_ = std::max(alone_areas_swept_, kFirstAloneAreaId - assignment_id + 1);
  } else {
    area_done_id_ = assignment_id;
  }
}

void TeamMember::Receive() {
  for (control::TeamMessage& message : link_.Receive()) {
    if (auto* state = std::get_if<control::TeamState>(&message)) {
      if (!state_ || state->time_s >= state_->time_s) state_ = std::move(*state);
      ever_assigned_ = ever_assigned_ || OwnAssignment() != nullptr;
    } else if (auto* report = std::get_if<control::UavReport>(&message)) {
      if (report->uav_id == uav_id_) continue;
      auto [it, inserted] = peers_.try_emplace(report->uav_id, *report);
      if (!inserted && report->time_s >= it->second.time_s) it->second = std::move(*report);
    }
  }
}

void TeamMember::Receive(double received_s) {
  const double previous_state_s = state_ ? state_->time_s : -1.0;
  const bool heard_before = state_.has_value();
  Receive();
  if (!state_ || state_->time_s == previous_state_s) return;
  // Quick to learn a longer delay, slow to forget it: a claim that gives up before its answer
  // can arrive is asked again and again, and never granted.
  const double delay_s = std::max(received_s - state_->time_s, 0.0);
  state_delay_s_ = std::max(delay_s, 0.9 * state_delay_s_ + 0.1 * delay_s);
  if (heard_before && last_state_arrival_s_ >= 0.0) {
    const double gap_s = std::max(received_s - last_state_arrival_s_, 0.0);
    state_gap_s_ = state_gap_s_ == 0.0 ? gap_s : 0.9 * state_gap_s_ + 0.1 * gap_s;
  }
  last_state_arrival_s_ = received_s;
}

double TeamMember::ClaimRoundTrip_s() const {
  if (last_state_arrival_s_ < 0.0) return 0.0;
  return params_.report_period_s + 2.0 * state_delay_s_ + state_gap_s_;
}

void TeamMember::ReportIfDue(double time_s, control::UavReport report) {
  if (time_s + 1e-9 < next_report_s_) return;
  next_report_s_ = (next_report_s_ < 0.0 ? time_s : next_report_s_) + params_.report_period_s;
  report.uav_id = uav_id_;
  report.time_s = time_s;
  report.area_done_id = area_done_id_;
  if (claim_) report.claim = control::ClaimRequest{claim_->seq, claim_->p_W_target};
  link_.Send(report);
}

std::optional<control::Assignment> TeamMember::assignment() const {
  const control::Assignment* own = OwnAssignment();
  if (own == nullptr || own->id == area_done_id_) return std::nullopt;
  return *own;
}

void TeamMember::Claim(int target_id, const Eigen::Vector3d& p_W_target) {
  claim_ = OwnClaim{target_id, next_claim_seq_++, p_W_target};
}

void TeamMember::UpdateClaimedPosition(const Eigen::Vector3d& p_W_target) {
  if (claim_) claim_->p_W_target = p_W_target;
}

void TeamMember::Release() {
  claim_.reset();
}

TeamMember::ClaimStatus TeamMember::claim_status() const {
  if (!claim_) return ClaimStatus::kNone;
  if (state_) {
    for (const control::ClaimDecision& decision : state_->claims) {
      if (decision.uav_id == uav_id_ && decision.seq == claim_->seq) {
        return decision.granted ? ClaimStatus::kGranted : ClaimStatus::kRefused;
      }
    }
  }
  return ClaimStatus::kPending;
}

std::optional<int> TeamMember::claimed_target() const {
  if (!claim_) return std::nullopt;
  return claim_->target_id;
}

bool TeamMember::ClaimedByOther(const Eigen::Vector3d& p_W) const {
  if (!state_) return false;
  for (const control::ClaimDecision& decision : state_->claims) {
    if (decision.uav_id != uav_id_ && decision.granted &&
        (decision.p_W_target - p_W).norm() <= state_->claim_radius_m) {
      return true;
    }
  }
  return false;
}

const control::Assignment* TeamMember::OwnAssignment() const {
  if (!state_) return nullptr;
  for (const control::MemberStatus& member : state_->members) {
    if (member.uav_id == uav_id_) return member.assignment ? &*member.assignment : nullptr;
  }
  return nullptr;
}

bool TeamMember::LentToAnother(const Eigen::Vector2d& p_W) const {
  if (!state_) return false;
  const control::Assignment* own = OwnAssignment();
  // Assignment ids only grow: of two areas that overlap, the later one stands.
  const int own_id = own != nullptr && own->area.Contains(p_W) ? own->id : -1;
  for (const control::MemberStatus& member : state_->members) {
    const bool in_its_cell = member.uav_id >= 0 &&
                             member.uav_id < static_cast<int>(plan_.cells.size()) &&
                             plan_.cells[member.uav_id].Contains(p_W);
    if (member.uav_id != uav_id_ && member.alive && member.assignment && !in_its_cell &&
        member.assignment->id > own_id && member.assignment->area.Contains(p_W)) {
      return true;
    }
  }
  return false;
}

bool TeamMember::OwnCellHolds(const Eigen::Vector2d& p_W) const {
  if (!plan_.own_cell) return false;
  const bool inside = plan_.own_cell->Contains(p_W);
  if (plan_.cells.empty()) return inside;
  for (int k = 0; k < std::min(uav_id_, static_cast<int>(plan_.cells.size())); ++k) {
    if (plan_.cells[k].SignedDistance_m(p_W) >= -params_.shared_edge_m) return false;
  }
  return plan_.own_cell->SignedDistance_m(p_W) >= -params_.shared_edge_m;
}

bool TeamMember::MayTakeUnanswered(const Eigen::Vector3d& p_W) const {
  // The manager keeps the owner's assignment whole when it lends part of it to a helper
  // heard while the owner was not: the lent part is the helper's now.
  if (LentToAnother(p_W.head<2>())) return false;
  // Inside its own cell the shared edges decide, whatever the manager's assignment (its
  // first is that cell); out of it, an area the manager lent it is its own.
  const control::Assignment* assignment = OwnAssignment();
  const bool lent_to_it = assignment != nullptr && assignment->area.Contains(p_W.head<2>()) &&
                          !(plan_.own_cell && plan_.own_cell->Contains(p_W.head<2>()));
  if (!OwnCellHolds(p_W.head<2>()) && !lent_to_it) return false;
  const double radius_m = claim_radius_m();
  const auto near = [&](const Eigen::Vector3d& other_W) {
    return (other_W - p_W).norm() <= radius_m;
  };
  for (const auto& [id, report] : peers_) {
    if (report.claim && near(report.claim->p_W_target)) return false;
  }
  if (!state_) return true;
  for (const control::ClaimDecision& decision : state_->claims) {
    if (decision.uav_id != uav_id_ && near(decision.p_W_target)) return false;
  }
  return std::none_of(state_->popped_W.begin(), state_->popped_W.end(), near);
}

std::vector<Eigen::Vector3d> TeamMember::TeamPopped_W() const {
  return state_ ? state_->popped_W : std::vector<Eigen::Vector3d>{};
}

std::vector<Eigen::Vector3d> TeamMember::TeamSighted_W() const {
  return state_ ? state_->sighted_W : std::vector<Eigen::Vector3d>{};
}

double TeamMember::claim_radius_m() const {
  return state_ ? state_->claim_radius_m : control::TeamState{}.claim_radius_m;
}

std::vector<control::Neighbour> TeamMember::Neighbours(double time_s) const {
  std::vector<control::Neighbour> neighbours;
  for (const auto& [id, report] : peers_) {
    if (!report.healthy || time_s - report.time_s > params_.neighbour_timeout_s) continue;
    neighbours.push_back({id, report.p_W, report.v_W, report.time_s, report.mission_over});
  }
  return neighbours;
}

}  // namespace talon::nodes
