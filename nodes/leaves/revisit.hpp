#pragma once

#include <optional>

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"
#include "control/guidance/revisit_planner.hpp"

namespace talon::nodes {

/// Goes back to look at the target's recorded position from standoff_m away, a little above
/// its height (clear of the pole), facing it (control::RevisitPlanner, kept inside the geofence).
/// SUCCESS there; FAILURE when no viewpoint fits inside the fence or after timeout_s.
class Revisit : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Fly to a stand-off viewpoint facing the target's recorded position.";
  static bt::PortList Ports();
  Revisit(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}

  bt::Input<int> target_;
  bt::Input<double> standoff_m_;
  bt::Input<double> speed_m_s_;
  bt::Input<double> height_above_m_;
  bt::Input<double> timeout_s_;
  std::optional<control::RevisitPlanner> planner_;
  control::RevisitPlanner::Viewpoint viewpoint_;
  double give_up_s_ = 0.0;
};

}  // namespace talon::nodes
