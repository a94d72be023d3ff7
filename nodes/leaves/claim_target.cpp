#include "nodes/leaves/claim_target.hpp"

#include <algorithm>

#include "bt/core/errors.hpp"
#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList ClaimTarget::Ports() {
  return {
      bt::InputPort<int>("target", "the balloon to claim"),
      bt::InputPort<double>("timeout_s", "3",
                            "fail if the task manager has not answered by then, or by the "
                            "radio's measured round trip when that is longer")
          .Positive(),
      bt::InputPort<double>("max_wait_s", "10",
                            "never wait longer than this for the answer, whatever the "
                            "radio's round trip (the UAV holds still while it waits)")
          .Positive(),
      bt::InputPort<bool>("take_own_unanswered", "true",
                          "unanswered in time (a lossy or late radio), take the balloon anyway "
                          "when it lies in this UAV's own area and no other UAV's claim is heard "
                          "near it; with the manager already silent, decide so at once")};
}

ClaimTarget::ClaimTarget(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      target_(config, "target"),
      timeout_s_(config, "timeout_s"),
      max_wait_s_(config, "max_wait_s"),
      take_own_unanswered_(config, "take_own_unanswered") {}

bt::NodeStatus ClaimTarget::OnStart() {
  MissionContext& mission = MissionOf(*this);
  TeamMember* team = mission.team();
  if (team == nullptr) {
    throw bt::RuntimeError("this UAV flies alone: there is no task manager to claim from");
  }
  const int target_id = target_.Get();
  const BelievedBalloon& target = TargetOf(mission, target_id);
  mission.SetCurrentTarget(target_id);
  if (team->claimed_target() != target_id ||
      team->claim_status() == TeamMember::ClaimStatus::kRefused) {
    team->Claim(target_id, target.p_W);
  }
  started_s_ = now_s();
  if (team->claim_status() == TeamMember::ClaimStatus::kPending && take_own_unanswered_.Get() &&
      team->ManagerSilent(now_s())) {
    // With the manager silent the wait would decide nothing: a UAV that stopped for it each
    // time a balloon not its own came into view would sweep no further.
    return UnansweredOutcome(*team, target);
  }
  return OnRunning();
}

bt::NodeStatus ClaimTarget::UnansweredOutcome(TeamMember& team, const BelievedBalloon& target) {
  // The claim stays in this UAV's reports, so the manager holds it once it hears.
  if (take_own_unanswered_.Get() && team.MayTakeUnanswered(target.p_W)) {
    return bt::NodeStatus::kSuccess;
  }
  team.Release();
  SetFailureReason(
      "the task manager did not answer in time, and the balloon is not this UAV's to take "
      "alone");
  return bt::NodeStatus::kFailure;
}

bt::NodeStatus ClaimTarget::OnRunning() {
  TeamMember& team = *MissionOf(*this).team();
  switch (team.claim_status()) {
    case TeamMember::ClaimStatus::kGranted:
      return bt::NodeStatus::kSuccess;
    case TeamMember::ClaimStatus::kRefused:
      team.Release();
      SetFailureReason("refused: another UAV holds it, or it is popped");
      return bt::NodeStatus::kFailure;
    case TeamMember::ClaimStatus::kNone:
      SetFailureReason("the claim was released while waiting for the answer");
      return bt::NodeStatus::kFailure;
    case TeamMember::ClaimStatus::kPending:
      break;
  }
  // On a late radio the answer cannot come back within timeout_s: giving up then would
  // release the claim the manager is about to grant, and ask again, forever. A round trip
  // beyond max_wait_s brings that back for balloons not this UAV's own; holding still for it
  // at every claim would cost more.
  const double wait_s =
      std::min(std::max(timeout_s_.Get(), team.ClaimRoundTrip_s()), max_wait_s_.Get());
  if (now_s() >= started_s_ + wait_s) {
    return UnansweredOutcome(team, TargetOf(MissionOf(*this), target_.Get()));
  }
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
