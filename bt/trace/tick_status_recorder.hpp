#pragma once

#include <vector>

#include "bt/core/tree.hpp"

namespace talon::bt {

/// Remembers, for each node, the last status it reached during the current tick other than
/// IDLE, so a display can show what happened even though BehaviorTree.CPP semantics reset
/// finished nodes to IDLE before the tick ends.
class TickStatusRecorder : public TreeObserver {
 public:
  explicit TickStatusRecorder(Tree& tree);
  ~TickStatusRecorder() override;
  TickStatusRecorder(const TickStatusRecorder&) = delete;
  TickStatusRecorder& operator=(const TickStatusRecorder&) = delete;

  void OnTickStart(std::int64_t tick, double time_s) override;
  void OnStatusChange(const TreeNode& node, NodeStatus previous, NodeStatus next,
                      double time_s) override;
  void OnTickEnd(std::int64_t tick, double time_s, NodeStatus root_status) override;
  bool WantsTickedNodes() const override { return true; }

  /// What the node did this tick: its last non-IDLE status, else its current status.
  NodeStatus ShownStatus(const TreeNode& node) const;
  bool WasTicked(const TreeNode& node) const;

 private:
  Tree& tree_;
  std::vector<NodeStatus> reached_;
  std::vector<bool> changed_;
  std::vector<bool> ticked_;
};

}  // namespace talon::bt
