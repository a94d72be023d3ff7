#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/sync_action_node.hpp"

namespace talon::nodes {

/// Picks the nearest balloon by depth among those in view that are not believed popped and
/// have had fewer than max_attempts approaches, and writes its id to `target`. FAILURE when
/// there is none. With several in view, the reference design takes them nearest first.
class SelectTarget : public bt::SyncActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Write the nearest balloon in view, not believed popped, to target.";
  static bt::PortList Ports();
  SelectTarget(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnTick() override;

  bt::Output<int> target_;
  bt::Input<int> min_consecutive_;
  bt::Input<int> max_attempts_;
  bt::Input<double> verify_beyond_m_;
};

}  // namespace talon::nodes
