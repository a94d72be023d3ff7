#include "bt/actions/test_action.hpp"

namespace talon::bt {

TestAction::TestAction(std::string name, const NodeConfig& config)
    : ActionNode(std::move(name), config),
      script_(Input<std::string>(config, kScript).Get(), kScript, true) {}

}  // namespace talon::bt
