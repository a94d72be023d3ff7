#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"

namespace talon::nodes {

/// Writes the area the task manager has given this UAV to search (its Voronoi cell, or an
/// area handed over from a failed UAV) as polygon text for SearchArea's `area` port, with
/// its id for AreaSearched. RUNNING until the manager has said (at the start, and between
/// an area swept and the next); with the manager silent (TeamMember::ManagerSilent) or
/// counting this UAV failed (TeamMember::CountedFailed), the area to sweep alone
/// (TeamMember::AloneAssignment); FAILURE when nothing comes by timeout_s; a
/// fault of the tree (bt::RuntimeError) when the UAV flies alone.
class AssignedArea : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Write the area the task manager has given this UAV to search.";
  static bt::PortList Ports();
  AssignedArea(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}

  bt::Output<std::string> area_;
  bt::Output<int> area_id_;
  bt::Input<double> timeout_s_;
  bt::Input<bool> alone_sweeps_arena_;
  double give_up_s_ = 0.0;
};

}  // namespace talon::nodes
