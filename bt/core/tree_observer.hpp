#pragma once

#include <cstdint>
#include <string>

#include "bt/core/errors.hpp"
#include "bt/core/node_status.hpp"

namespace talon::bt {

class TreeNode;

/// Sees everything a tree does. Every status change reaches OnStatusChange in the order it
/// happens (BehaviorTree.CPP's StatusChangeLogger order), stamped with the mission time.
class TreeObserver {
 public:
  virtual ~TreeObserver() = default;
  virtual void OnTickStart(std::int64_t tick, double time_s) {
    (void)tick;
    (void)time_s;
  }
  virtual void OnStatusChange(const TreeNode& node, NodeStatus previous, NodeStatus next,
                              double time_s) = 0;
  /// After the tick; `ticked_uids` lists each node ticked this tick once, in first-tick order,
  /// when the observer asked for it (WantsTickedNodes).
  virtual void OnTickEnd(std::int64_t tick, double time_s, NodeStatus root_status) {
    (void)tick;
    (void)time_s;
    (void)root_status;
  }
  virtual void OnError(const TickError& error, double time_s) {
    (void)error;
    (void)time_s;
  }
  /// Recording which nodes a tick visited costs a little per node; only pay when asked.
  virtual bool WantsTickedNodes() const { return false; }
};

}  // namespace talon::bt
