#pragma once

#include <vector>

#include "bt/core/control_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::bt {

/// Ticks every unfinished child on each tick.
/// SUCCESS once `success_count` children have succeeded; FAILURE once `failure_count` have
/// failed or success has become impossible; otherwise RUNNING. A negative count n means
/// children + n + 1 (so -1 is "all"). Thresholds are checked after each child, so a tick
/// may end before later children are ticked; on completion the others are halted. Finished
/// children are not ticked again within a run. Halting resets every child.
class Parallel : public ControlNode {
 public:
  static constexpr std::string_view kSuccessCount = "success_count";
  static constexpr std::string_view kFailureCount = "failure_count";
  static constexpr std::string_view kDescription =
      "Ticks all unfinished children every tick. SUCCESS when success_count children succeed, "
      "FAILURE when failure_count fail or success is impossible, else RUNNING (negative counts: "
      "children + n + 1). Completion and halting halt the rest.";

  static PortList Ports() {
    return {InputPort<int>(kSuccessCount, "-1", "children that must succeed (-1: all)"),
            InputPort<int>(kFailureCount, "1", "children whose failure fails the node")};
  }

  Parallel(std::string name, const NodeConfig& config);
  void Validate() const override;

 private:
  NodeStatus Tick() override;
  void Halt() override;
  int Threshold(int count) const;
  void Clear();

  Input<int> success_count_port_;
  Input<int> failure_count_port_;
  std::vector<std::uint8_t> completed_;
  int success_count_ = 0;
  int failure_count_ = 0;
};

}  // namespace talon::bt
