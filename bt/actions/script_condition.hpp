#pragma once

#include "bt/core/condition_node.hpp"
#include "bt/core/ports.hpp"
#include "bt/script/script.hpp"

namespace talon::bt {

/// SUCCESS when the expression in `code` holds (non-zero, true), else FAILURE.
class ScriptCondition : public ConditionNode {
 public:
  static constexpr std::string_view kCode = "code";
  static constexpr std::string_view kDescription =
      "SUCCESS when the expression in `code` holds, else FAILURE.";
  static PortList Ports() { return {InputPort<std::string>(kCode, "expression to test")}; }

  ScriptCondition(std::string name, const NodeConfig& config);

 private:
  bool Check() override { return script_.ExecuteAsCondition(); }

  Script script_;
};

}  // namespace talon::bt
