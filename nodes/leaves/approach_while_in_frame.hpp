#pragma once

#include <optional>

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"
#include "control/common/velocity_command.hpp"
#include "nodes/mission/mission_context.hpp"

namespace talon::nodes {

/// The reference design's terminal phase: fly along the ray through the target's pixel
/// (control::PixelDirectionGuidance, aiming the spike, slowing to terminal_speed_m_s near the
/// balloon) while it stays in frame, never dropping below the top of its pole close in.
/// SUCCESS when the spike has reached it (range under pass_range_m, or inside
/// contact_range_m for max_push_s: pushing, not popping) or it leaves the frame at close
/// range (popped, or passed); FAILURE when it is lost further out, or after timeout_s. Each
/// start counts as an attempt on the target.
class ApproachWhileInFrame : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Fly along the target pixel's ray while it stays in frame; SUCCESS when it leaves the "
      "frame at close range.";
  static bt::PortList Ports();
  ApproachWhileInFrame(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}
  /// Backs off the way it came and climbs, for retreat_s: the approach then succeeds (Revisit
  /// and ConfirmPopped tell whether it burst).
  bt::NodeStatus BeginRetreat(MissionContext& mission);
  /// Raises last_command_'s climb so that the vehicle stays no lower than
  /// max_below_centre_m under the target's highest close sighting.
  void KeepAboveFloor(const MissionContext& mission);
  /// In a strong wind, close to the target and further round from downwind than
  /// max_off_downwind_deg.
  bool UpwindOfTarget(const MissionContext& mission, const BelievedBalloon& target) const;

  bt::Input<int> target_;
  bt::Input<double> speed_m_s_;
  bt::Input<double> terminal_speed_m_s_;
  bt::Input<double> close_range_m_;
  bt::Input<double> pass_range_m_;
  bt::Input<double> contact_range_m_;
  bt::Input<double> max_push_s_;
  bt::Input<double> max_below_centre_m_;
  bt::Input<double> floor_range_m_;
  bt::Input<double> aim_above_m_;
  bt::Input<double> lost_timeout_s_;
  bt::Input<double> max_off_downwind_deg_;
  bt::Input<double> strong_wind_m_s_;
  bt::Input<double> upwind_check_range_m_;
  bt::Input<double> terminal_margin_m_;
  bt::Input<double> retreat_speed_m_s_;
  bt::Input<double> retreat_climb_m_s_;
  bt::Input<double> retreat_s_;
  bt::Input<double> timeout_s_;
  double give_up_s_ = 0.0;
  /// Set once the approach is over: the retreat's command, and until when it is flown.
  std::optional<double> retreat_until_s_;
  control::VelocityCommand retreat_command_;
  double last_range_m_ = 0.0;
  control::VelocityCommand last_command_;
  std::optional<double> contact_since_s_;
  /// The target's highest centre sighted from inside floor_range_m this approach.
  std::optional<double> highest_close_z_m_;
};

}  // namespace talon::nodes
