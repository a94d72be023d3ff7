#pragma once

#include <vector>

#include "bt/core/control_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::bt {

/// Ticks every unfinished child until all have finished.
/// RUNNING until every child has finished; then FAILURE if at least `max_failures` failed
/// (negative n means children + n + 1, so -1 needs every child to fail), else SUCCESS.
/// Halting resets every child.
class ParallelAll : public ControlNode {
 public:
  static constexpr std::string_view kMaxFailures = "max_failures";
  static constexpr std::string_view kDescription =
      "Ticks all unfinished children until every one has finished; then FAILURE if at least "
      "max_failures failed (negative: children + n + 1), else SUCCESS. Halting resets all "
      "children.";

  static PortList Ports() {
    return {InputPort<int>(kMaxFailures, "1", "failures that make the node fail")};
  }

  ParallelAll(std::string name, const NodeConfig& config);
  void Validate() const override;

 private:
  NodeStatus Tick() override;
  void Halt() override;
  int Threshold(int max_failures) const;

  Input<int> max_failures_port_;
  std::vector<std::uint8_t> completed_;
  int completed_count_ = 0;
  int failure_count_ = 0;
};

}  // namespace talon::bt
