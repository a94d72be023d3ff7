#include "bt/controls/switch_node.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace talon::bt {
namespace {

// BehaviorTree.CPP parses a leading number and ignores the rest ("3.000000" reads as 3).
bool LeadingInteger(const std::string& text, const ScriptEnums* enums, long long& out) {
  if (enums != nullptr) {
    if (auto found = enums->find(text); found != enums->end()) {
      out = found->second;
      return true;
    }
  }
  const auto [end, code] = std::from_chars(text.data(), text.data() + text.size(), out);
  return code == std::errc() && end != text.data();
}

bool LeadingReal(const std::string& text, double& out) {
  const auto [end, code] = std::from_chars(text.data(), text.data() + text.size(), out);
  return code == std::errc() && end != text.data();
}

}  // namespace

bool SwitchCaseMatches(const std::string& variable, const std::string& case_value,
                       const ScriptEnums* enums) {
  if (variable == case_value) return true;
  long long variable_int = 0;
  long long case_int = 0;
  if (LeadingInteger(variable, enums, variable_int) &&
      LeadingInteger(case_value, enums, case_int) && variable_int == case_int) {
    return true;
  }
  double variable_real = 0.0;
  double case_real = 0.0;
  constexpr double kEpsilon = static_cast<double>(std::numeric_limits<float>::epsilon());
  return LeadingReal(variable, variable_real) && LeadingReal(case_value, case_real) &&
         std::abs(variable_real - case_real) <= kEpsilon;
}

template <int N>
SwitchNode<N>::SwitchNode(std::string name, const NodeConfig& config)
    : ControlNode(std::move(name), config),
      variable_(config, kVariable),
      enums_(config.script_enums) {
  for (int index = 0; index < N; ++index)
    cases_[index].emplace(config, kCaseNames[index]);
}

namespace {

// The port's text without a copy when it holds a string, else converted into `buffer`.
const std::string* TextOf(const Input<std::string>& port, std::string& buffer) {
  if (const std::string* text = port.Peek()) return text;
  std::optional<std::string> converted = port.TryGet();
  if (!converted) return nullptr;
  buffer = std::move(*converted);
  return &buffer;
}

}  // namespace

template <int N>
NodeStatus SwitchNode<N>::Tick() {
  int match = N;
  std::string variable_buffer;
  if (const std::string* variable = TextOf(variable_, variable_buffer)) {
    std::string case_buffer;
    for (int index = 0; index < N; ++index) {
      const std::string* case_value = TextOf(*cases_[index], case_buffer);
      if (case_value != nullptr && SwitchCaseMatches(*variable, *case_value, enums_)) {
        match = index;
        break;
      }
    }
  }
  if (running_child_ != -1 && running_child_ != match) HaltChild(running_child_);
  const NodeStatus result = children_[match]->ExecuteTick();
  if (result == NodeStatus::kSkipped) {
    running_child_ = -1;
    return NodeStatus::kSkipped;
  }
  if (result == NodeStatus::kRunning) {
    running_child_ = match;
  } else {
    ResetChildren();
    running_child_ = -1;
  }
  return result;
}

template <int N>
void SwitchNode<N>::Halt() {
  running_child_ = -1;
  ControlNode::Halt();
}

template class SwitchNode<2>;
template class SwitchNode<3>;
template class SwitchNode<4>;
template class SwitchNode<5>;
template class SwitchNode<6>;

}  // namespace talon::bt
