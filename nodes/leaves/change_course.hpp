#pragma once

#include <Eigen/Core>
#include <optional>

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"
#include "nodes/mission/mission_context.hpp"

namespace talon::nodes {

/// Turns off the search toward the target's estimated position: flies to a point range_m *
/// 0.7 from it, at its height, facing it; the point lies downwind of the balloon when the
/// vehicle's tilt has told the wind (from_downwind; TiltWindEstimate), across the wind when
/// downwind is by the nets, else on the line to it. SUCCESS once
/// the target is in view within range_m from that side (at once if it already is); FAILURE
/// when the target is believed popped, or not so by timeout_s.
class ChangeCourse : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Fly toward the target until it is in view within range_m.";
  static bt::PortList Ports();
  ChangeCourse(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}
  /// The side of the balloon to come from, given the wind (within 75 degrees of it will do
  /// in a moderate wind, 45 in a strong one), and the direction from the balloon to aim
  /// for: the side turned toward the vehicle by nearly as much, so that no detour is flown
  /// to reach its middle.
  struct ApproachSide {
    Eigen::Vector2d preferred_W;
    Eigen::Vector2d aim_W;
  };
  /// nullopt: straight from here.
  std::optional<ApproachSide> PreferredSide(const MissionContext& mission,
                                            const Eigen::Vector3d& p_WT, double range_m) const;

  bt::Input<int> target_;
  bt::Input<double> range_m_;
  bt::Input<double> speed_mps_;
  bt::Input<double> timeout_s_;
  bt::Input<bool> from_downwind_;
  double give_up_s_ = 0.0;
};

}  // namespace talon::nodes
