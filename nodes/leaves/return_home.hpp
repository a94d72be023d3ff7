#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"

namespace talon::nodes {

/// Flies to the point above the take-off spot at altitude_m, facing the way it flies;
/// SUCCESS within tolerance_m of it.
class ReturnHome : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Fly to above the take-off spot; SUCCESS within tolerance_m.";
  static bt::PortList Ports();
  ReturnHome(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}

  bt::Input<double> altitude_m_;
  bt::Input<double> speed_m_s_;
  bt::Input<double> tolerance_m_;
  bt::Input<double> timeout_s_;
  double give_up_s_ = 0.0;
};

}  // namespace talon::nodes
