#include "bt/core/port_info.hpp"

#include <stdexcept>

#include "bt/blackboard/text_conversion.hpp"

namespace talon::bt {
namespace {

// A constraint that cannot apply is a mistake in a node type's Ports(), found the first time
// the type is registered.
void RequireConstrainable(const PortInfo& port, bool numeric) {
  const auto fail = [&](const std::string& why) {
    throw std::logic_error("port '" + port.name + "': " + why);
  };
  if (port.direction == PortDirection::kOutput) fail("an output port takes no constraint");
  if (!numeric) return;
  const bool is_number = port.type != nullptr && (port.type->kind == ValueKind::kInteger ||
                                                  port.type->kind == ValueKind::kReal);
  if (!is_number) fail("a bound needs a numeric port, not '" + port.type_name + "'");
}

PortInfo WithBound(PortInfo&& port, std::optional<PortConstraint::Bound> PortConstraint::*side,
                   PortConstraint::Bound bound) {
  RequireConstrainable(port, true);
  port.constraint.*side = bound;
  return std::move(port);
}

}  // namespace

PortInfo PortInfo::AtLeast(double minimum) && {
  return WithBound(std::move(*this), &PortConstraint::minimum, {minimum, false});
}
PortInfo PortInfo::Above(double minimum) && {
  return WithBound(std::move(*this), &PortConstraint::minimum, {minimum, true});
}
PortInfo PortInfo::AtMost(double maximum) && {
  return WithBound(std::move(*this), &PortConstraint::maximum, {maximum, false});
}
PortInfo PortInfo::Below(double maximum) && {
  return WithBound(std::move(*this), &PortConstraint::maximum, {maximum, true});
}

PortInfo PortInfo::OneOf(std::initializer_list<std::string_view> values) && {
  RequireConstrainable(*this, false);
  for (std::string_view value : values)
    constraint.allowed.emplace_back(value);
  return std::move(*this);
}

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

std::string DefaultViolation(const PortInfo& port) {
  if (port.constraint.empty() || !port.default_text || port.type == nullptr ||
      IsBlackboardReference(*port.default_text)) {
    return "";
  }
  std::string error;
  const Value value = Value::Parse(*port.type, *port.default_text, error);
  if (value.empty()) return "default '" + *port.default_text + "' does not parse: " + error;
  if (port.constraint.Admits(value)) return "";
  return "default " + port.constraint.Violation(value);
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
