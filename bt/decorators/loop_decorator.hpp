#pragma once

#include "bt/core/decorator_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::bt {

/// The loop shared by RetryUntilSuccessful and Repeat, which are mirror images: the child is
/// run again each time it returns `kAgain` (FAILURE for Retry, SUCCESS for Repeat), up to the
/// count in `count_port` (-1: forever), and the other completed status ends the loop at once.
/// After a child that finished at once from IDLE the loop yields RUNNING, so the next run
/// starts on the next tick (BehaviorTree.CPP's wake-up behaviour); after a child that had been
/// RUNNING the next run starts in the same tick. Halting halts the child and forgets the count.
template <NodeStatus kAgain>
class LoopDecorator : public DecoratorNode {
 protected:
  static constexpr NodeStatus kDone =
      kAgain == NodeStatus::kFailure ? NodeStatus::kSuccess : NodeStatus::kFailure;

  LoopDecorator(std::string name, const NodeConfig& config, std::string_view count_port)
      : DecoratorNode(std::move(name), config), max_loops_(config, count_port) {}

  NodeStatus Tick() override {
    const int max_loops = max_loops_.Get();
    bool more = loops_ < max_loops || max_loops == -1;
    SetStatus(NodeStatus::kRunning);
    while (more) {
      const NodeStatus previous = child_->status();
      const NodeStatus child_status = child_->ExecuteTick();
      if (child_status == NodeStatus::kRunning) return NodeStatus::kRunning;
      ResetChild();
      if (child_status == NodeStatus::kSkipped) return NodeStatus::kSkipped;
      if (child_status == kDone) {
        loops_ = 0;
        return kDone;
      }
      ++loops_;
      more = loops_ < max_loops || max_loops == -1;
      if (previous == NodeStatus::kIdle && more) return NodeStatus::kRunning;
    }
    loops_ = 0;
    return kAgain;
  }

  void Halt() override {
    loops_ = 0;
    DecoratorNode::Halt();
  }

 private:
  Input<int> max_loops_;
  int loops_ = 0;
};

}  // namespace talon::bt
