#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"

namespace talon::nodes {

/// Descends where it is at descent_m_s; SUCCESS once a commanded descent has not moved the
/// vehicle for settle_s while its estimated height is below touchdown_height_m, or within
/// touchdown_rise_m of where it read on the ground at the mission's start (on the ground, its
/// motors idle).
class Land : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Descend in place; SUCCESS once settled on the ground.";
  static bt::PortList Ports();
  Land(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}

  bt::Input<double> descent_m_s_;
  bt::Input<double> touchdown_height_m_;
  bt::Input<double> touchdown_rise_m_;
  bt::Input<double> settle_s_;
  bt::Input<double> timeout_s_;
  double still_since_s_ = -1.0;
  double still_z_m_ = 0.0;
  double give_up_s_ = 0.0;
};

}  // namespace talon::nodes
