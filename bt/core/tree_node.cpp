#include "bt/core/tree_node.hpp"

#include "bt/core/node_arena.hpp"
#include "bt/core/node_conditions.hpp"
#include "bt/core/node_manifest.hpp"

namespace talon::bt {
namespace {

// Adds the node to a fault that does not name one yet; the innermost node is the culprit.
[[noreturn]] void RethrowWithNode(const TreeNode& node) {
  try {
    throw;
  } catch (NodeRuntimeError&) {
    throw;
  } catch (const std::exception& error) {
    throw NodeRuntimeError(
        TickError{node.uid(), std::string(node.path()), node.registration_id(), error.what()});
  }
}

}  // namespace

TreeNode::TreeNode(std::string name, const NodeConfig& config)
    : name_(std::move(name)),
      config_(&config),
      context_(config.context),
      conditions_(config.conditions.get()) {}

void NodeDestroyer::operator()(TreeNode* node) const noexcept {
  node->~TreeNode();
}

const std::string& TreeNode::registration_id() const {
  return config_->registration_id();
}

NodeStatus TreeNode::ExecuteTick() {
  if (context_->records_ticked()) context_->MarkTicked(config_->uid);
  NodeStatus result = NodeStatus::kIdle;
  // A reason belongs to the tick that gave it: a later failure must not inherit it.
  failure_reason_.clear();
  try {
    result = conditions_ == nullptr ? Tick() : TickWithConditions();
    if (result == NodeStatus::kIdle) {
      throw RuntimeError("returned IDLE; a tick must return RUNNING, SUCCESS, FAILURE or SKIPPED");
    }
  } catch (...) {
    RethrowWithNode(*this);
  }
  // SKIPPED goes to the parent but the node stays as it was (IDLE), as in BehaviorTree.CPP.
  if (result != NodeStatus::kSkipped) SetStatus(result);
  if (reset_after_tick_ != nullptr && IsCompleted(reset_after_tick_->status_)) {
    reset_after_tick_->ResetStatus();
  }
  return result;
}

NodeStatus TreeNode::TickWithConditions() {
  const std::optional<NodeStatus> decided = CheckPreConditions();
  const NodeStatus result = decided ? *decided : Tick();
  if (IsCompleted(result)) RunPostConditions(result);
  return result;
}

std::optional<NodeStatus> TreeNode::CheckPreConditions() {
  using C = NodeConditions;
  for (int index = 0; index < C::kPreCount; ++index) {
    const Script& script = conditions_->pre[index];
    if (script.empty()) continue;
    if (status_ == NodeStatus::kIdle || status_ == NodeStatus::kSkipped) {
      const bool holds = script.ExecuteAsCondition();
      if (holds) {
        if (index == C::kFailureIf) return NodeStatus::kFailure;
        if (index == C::kSuccessIf) return NodeStatus::kSuccess;
        if (index == C::kSkipIf) return NodeStatus::kSkipped;
      } else if (index == C::kWhile) {
        return NodeStatus::kSkipped;
      }
    } else if (status_ == NodeStatus::kRunning && index == C::kWhile) {
      if (!script.ExecuteAsCondition()) {
        HaltNode();
        return NodeStatus::kSkipped;
      }
    }
  }
  return std::nullopt;
}

void TreeNode::RunPostConditions(NodeStatus status) {
  using C = NodeConditions;
  if (status == NodeStatus::kSuccess) {
    conditions_->post[C::kOnSuccess].Execute();
  } else if (status == NodeStatus::kFailure) {
    conditions_->post[C::kOnFailure].Execute();
  }
  conditions_->post[C::kAlways].Execute();
}

void TreeNode::HaltNode() {
  Halt();
  if (conditions_ != nullptr) {
    try {
      conditions_->post[NodeConditions::kOnHalted].Execute();
    } catch (...) {
      RethrowWithNode(*this);
    }
  }
}

void TreeNode::SetStatus(NodeStatus status) {
  const NodeStatus previous = status_;
  status_ = status;
  if (previous != status && context_->has_observers()) {
    context_->NotifyStatus(*this, previous, status);
  }
}

void TreeNode::ResetStatus() {
  const NodeStatus previous = status_;
  status_ = NodeStatus::kIdle;
  if (previous != NodeStatus::kIdle && context_->has_observers()) {
    context_->NotifyStatus(*this, previous, NodeStatus::kIdle);
  }
}

}  // namespace talon::bt
