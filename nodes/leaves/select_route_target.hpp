#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/sync_action_node.hpp"

namespace talon::nodes {

/// For strategies that map first and intercept after: picks, among every balloon believed in
/// (in view or not) that is not believed popped and has had fewer than max_attempts
/// approaches, the one nearest the vehicle, so that repeated calls fly a nearest-neighbour
/// route. Writes its id to `target`; FAILURE when none is left.
class SelectRouteTarget : public bt::SyncActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Write the nearest believed balloon not popped to target: the next stop of the route.";
  static bt::PortList Ports();
  SelectRouteTarget(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnTick() override;

  bt::Output<int> target_;
  bt::Input<int> max_attempts_;
};

}  // namespace talon::nodes
