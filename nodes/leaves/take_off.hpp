#pragma once

#include <Eigen/Core>

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"

namespace talon::nodes {

/// Climbs straight up from where the vehicle stands to altitude_m above the ground, holding
/// its place and heading; SUCCESS there, FAILURE after timeout_s.
class TakeOff : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Climb straight up to altitude_m; SUCCESS within tolerance_m of it.";
  static bt::PortList Ports();
  TakeOff(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}

  bt::Input<double> altitude_m_;
  bt::Input<double> climb_speed_m_s_;
  bt::Input<double> tolerance_m_;
  bt::Input<double> timeout_s_;
  Eigen::Vector3d p_W_start_ = Eigen::Vector3d::Zero();
  double give_up_s_ = 0.0;
};

}  // namespace talon::nodes
