#pragma once

#include <optional>
#include <string>

#include "bt/core/node_config.hpp"
#include "bt/core/node_status.hpp"
#include "bt/core/tree_context.hpp"

namespace talon::bt {

/// The base of every node. The engine owns ExecuteTick (pre-conditions, the node's Tick,
/// post-conditions, the status change and its notification); node types implement Tick and
/// Halt, or the friendlier hooks of the leaf bases (SyncActionNode::OnTick,
/// StatefulActionNode::OnStart/OnRunning/OnHalted, ConditionNode::Check).
class TreeNode {
 public:
  TreeNode(std::string name, const NodeConfig& config);
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;
  virtual ~TreeNode() = default;

  /// Ticks the node once, as its parent does.
  NodeStatus ExecuteTick();
  /// Stops a RUNNING node (its Halt), then runs its _onHalted script.
  void HaltNode();
  /// Back to IDLE without halting, as a parent does to a completed child.
  void ResetStatus();

  NodeStatus status() const { return status_; }
  const std::string& name() const { return name_; }
  std::string_view path() const { return config_->path; }
  const std::string& registration_id() const;
  int uid() const { return config_->uid; }
  NodeKind kind() const { return config_->kind; }
  const NodeConfig& config() const { return *config_; }
  Blackboard& blackboard() const { return *config_->blackboard; }

  /// Called once the tree is built; throws std::invalid_argument when the node cannot work
  /// with its children or ports as given (a threshold above the number of children).
  virtual void Validate() const {}

  /// A service the program lent the tree (TreeContext::Provide); nullptr when none.
  template <typename Service>
  Service* FindService() const {
    return context_->Find<Service>();
  }

  /// Why the node last returned FAILURE, if it said; the trace records it.
  const std::string& failure_reason() const { return failure_reason_; }

 protected:
  virtual NodeStatus Tick() = 0;
  /// Default: back to IDLE. Control nodes and decorators halt their children first.
  virtual void Halt() { ResetStatus(); }

  void SetStatus(NodeStatus status);
  /// Mission time of the tick in progress, from the tick; never the wall clock.
  double now_s() const { return context_->now_s(); }
  void SetFailureReason(std::string_view reason) { failure_reason_.assign(reason); }
  /// Decorators name their child so a completed child is reset after the decorator's own
  /// status is set, in BehaviorTree.CPP's order.
  void ResetChildAfterTick(TreeNode* child) { reset_after_tick_ = child; }

 private:
  NodeStatus TickWithConditions();
  std::optional<NodeStatus> CheckPreConditions();
  void RunPostConditions(NodeStatus status);

  std::string name_;
  const NodeConfig* config_ = nullptr;
  TreeContext* context_ = nullptr;
  const NodeConditions* conditions_ = nullptr;
  TreeNode* reset_after_tick_ = nullptr;
  std::string failure_reason_;
  NodeStatus status_ = NodeStatus::kIdle;
};

}  // namespace talon::bt
