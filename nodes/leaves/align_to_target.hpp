#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"

namespace talon::nodes {

/// Holds position and yaws toward the target until its bearing error is under tolerance_deg:
/// measured on the image when the target is in view (the pixel's angle from the optical
/// axis), from the estimated position otherwise. SUCCESS only with the target in view;
/// FAILURE after timeout_s.
class AlignToTarget : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Yaw toward the target until the bearing error is under tolerance_deg.";
  static bt::PortList Ports();
  AlignToTarget(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}

  bt::Input<int> target_;
  bt::Input<double> tolerance_deg_;
  bt::Input<double> timeout_s_;
  double give_up_s_ = 0.0;
};

}  // namespace talon::nodes
