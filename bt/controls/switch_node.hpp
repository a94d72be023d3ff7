#pragma once

#include <array>
#include <string>

#include "bt/core/control_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::bt {

/// True when two port texts name the same case: equal as text, as integers (scripting enum
/// names allowed) or as numbers within float epsilon, as BehaviorTree.CPP compares them.
bool SwitchCaseMatches(const std::string& variable, const std::string& case_value,
                       const ScriptEnums* enums);

/// Switch2 ... Switch6: N cases and a default, N + 1 children.
/// Ticks the child whose `case_i` equals `variable` (the last child when none does) and
/// returns its result; if the chosen case changes while another child runs, that child is
/// halted first. Halting resets every child.
template <int N>
class SwitchNode : public ControlNode {
 public:
  static constexpr int kMinChildren = N + 1;
  static constexpr int kMaxChildren = N + 1;
  static constexpr std::string_view kVariable = "variable";
  static constexpr std::array<std::string_view, 6> kCaseNames = {"case_1", "case_2", "case_3",
                                                                 "case_4", "case_5", "case_6"};
  static constexpr std::string_view kDescription =
      "N cases and a default (N + 1 children). Ticks the child whose case_i equals variable "
      "(text, integer, enum name or number), else the last child, and returns its result. A "
      "change of case halts the running child. Halting resets all children.";

  static PortList Ports() {
    PortList ports{InputPort<std::string>(kVariable, "value compared with the cases")};
    for (int index = 0; index < N; ++index) {
      ports.push_back(OptionalInputPort<std::string>(kCaseNames[index], "value of this case"));
    }
    return ports;
  }

  SwitchNode(std::string name, const NodeConfig& config);

 private:
  NodeStatus Tick() override;
  void Halt() override;

  Input<std::string> variable_;
  std::array<std::optional<Input<std::string>>, N> cases_;
  const ScriptEnums* enums_ = nullptr;
  int running_child_ = -1;
};

extern template class SwitchNode<2>;
extern template class SwitchNode<3>;
extern template class SwitchNode<4>;
extern template class SwitchNode<5>;
extern template class SwitchNode<6>;

}  // namespace talon::bt
