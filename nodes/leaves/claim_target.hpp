#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"

namespace talon::nodes {

struct BelievedBalloon;
class TeamMember;

/// Asks the task manager for the target before turning to it, so that two UAVs never chase
/// one balloon. RUNNING while the answer is on its way (the UAV holds still); SUCCESS when
/// granted; FAILURE when refused (another UAV holds it, or it is popped: the selection then
/// leaves it out) or unanswered by timeout_s, or by the round trip the radio has shown when
/// that is longer (TeamMember::ClaimRoundTrip_s), but never longer than max_wait_s: one long
/// silence would otherwise hold the UAV still for as long at every claim. With the manager
/// already silent (TeamMember::ManagerSilent) it decides at once, as unanswered. The claim is held
/// until ReleaseTarget, the target is popped, or the leaves move on to something else. A fault of
/// the tree when the UAV flies alone.
class ClaimTarget : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Claim the target from the task manager; SUCCESS when granted, FAILURE when refused.";
  static bt::PortList Ports();
  ClaimTarget(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}
  /// Unanswered: SUCCESS if take_own_unanswered and the balloon is this UAV's to take alone,
  /// else the claim is released and FAILURE.
  bt::NodeStatus UnansweredOutcome(TeamMember& team, const BelievedBalloon& target);

  bt::Input<int> target_;
  bt::Input<double> timeout_s_;
  bt::Input<double> max_wait_s_;
  bt::Input<bool> take_own_unanswered_;
  double started_s_ = 0.0;
};

}  // namespace talon::nodes
