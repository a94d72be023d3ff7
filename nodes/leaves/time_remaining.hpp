#pragma once

#include "bt/core/condition_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::nodes {

/// SUCCESS while at least min_remaining_s of the mission's time limit is left.
class TimeRemaining : public bt::ConditionNode {
 public:
  static constexpr std::string_view kDescription =
      "At least min_remaining_s of mission time is left.";
  static bt::PortList Ports();
  TimeRemaining(std::string name, const bt::NodeConfig& config);

 private:
  bool Check() override;

  bt::Input<double> min_remaining_s_;
};

}  // namespace talon::nodes
