#include "bt/actions/test_condition.hpp"

namespace talon::bt {

TestCondition::TestCondition(std::string name, const NodeConfig& config)
    : ConditionNode(std::move(name), config),
      script_(Input<std::string>(config, kScript).Get(), kScript, false) {}

}  // namespace talon::bt
