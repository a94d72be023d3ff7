#include "bt/core/port_info.hpp"

#include "bt/blackboard/text_conversion.hpp"

namespace talon::bt {

std::string_view ToModelElement(PortDirection direction) {
  switch (direction) {
    case PortDirection::kInput:
      return "input_port";
    case PortDirection::kOutput:
      return "output_port";
    case PortDirection::kInOut:
      return "inout_port";
  }
  return "input_port";
}

bool IsBlackboardReference(std::string_view text) {
  const std::string_view trimmed = detail::Trim(text);
  return trimmed.size() >= 3 && trimmed.front() == '{' && trimmed.back() == '}';
}

std::string_view ReferencedKey(std::string_view text, std::string_view port_name) {
  const std::string_view trimmed = detail::Trim(text);
  const std::string_view key = detail::Trim(trimmed.substr(1, trimmed.size() - 2));
  return key == "=" ? port_name : key;
}

}  // namespace talon::bt
