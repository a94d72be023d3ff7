#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"

namespace talon::nodes {

/// Flies to the point above the take-off spot at altitude_m, facing the way it flies;
/// SUCCESS within tolerance_m of it. Height is held on its own, at altitude_gain_per_s times
/// the height error up to climb_speed_m_s, not along the straight line to the goal: from
/// 80 m away a 2 m height error asks only 0.05 m/s along that line, which a climb-rate
/// estimate off by a little more (or a downdraught) undoes, and the vehicle sinks to the
/// ground on its way home.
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
  bt::Input<double> climb_speed_m_s_;
  bt::Input<double> altitude_gain_per_s_;
  double give_up_s_ = 0.0;
};

}  // namespace talon::nodes
