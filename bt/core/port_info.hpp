#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bt/blackboard/type_info.hpp"
#include "bt/core/port_constraint.hpp"

namespace talon::bt {

enum class PortDirection : std::uint8_t { kInput, kOutput, kInOut };

/// "input_port", "output_port", "inout_port": the element names of a TreeNodesModel.
std::string_view ToModelElement(PortDirection direction);

/// One declared port of a node type. `type` is nullptr for ports that accept any type
/// (SetBlackboard's value, ports declared in a TreeNodesModel without a type).
struct PortInfo {
  std::string name;
  PortDirection direction = PortDirection::kInput;
  const TypeInfo* type = nullptr;
  /// The type as a TreeNodesModel writes it ("int", "double", "std::string"); may name a type
  /// this program does not know when the port comes from a palette file.
  std::string type_name;
  std::optional<std::string> default_text;
  std::string description;
  /// Ports declared in a TreeNodesModel are never required.
  bool optional = false;
  /// Values the port accepts beyond its type; empty for most ports.
  PortConstraint constraint;

  /// Constraints, chained on a declaration; each is a logic_error on a port it cannot apply
  /// to (a bound on a text port, any constraint on an output):
  ///   InputPort<double>(kSpeed, "2.0", "cruise speed").Positive()
  ///   InputPort<double>(kOff, "100", "...").AtLeast(0.0).AtMost(180.0)
  ///   InputPort<std::string>(kMode, "lanes", "...").OneOf({"lanes", "spiral"})
  PortInfo AtLeast(double minimum) &&;
  PortInfo Above(double minimum) &&;
  PortInfo AtMost(double maximum) &&;
  PortInfo Below(double maximum) &&;
  PortInfo Positive() && { return std::move(*this).Above(0.0); }
  PortInfo NonNegative() && { return std::move(*this).AtLeast(0.0); }
  PortInfo OneOf(std::initializer_list<std::string_view> values) &&;

  /// Inputs without a default must be given in the XML.
  bool required() const {
    return !optional && direction != PortDirection::kOutput && !default_text;
  }
};

using PortList = std::vector<PortInfo>;

/// Marks a port that takes any blackboard type.
struct AnyType {};

template <typename T>
PortInfo MakePort(PortDirection direction, std::string_view name,
                  std::optional<std::string_view> default_text, std::string_view description) {
  PortInfo port;
  port.name = std::string(name);
  port.direction = direction;
  if constexpr (!std::is_same_v<T, AnyType>) {
    port.type = &TypeOf<T>();
    port.type_name = std::string(port.type->name);
  }
  if (default_text) port.default_text = std::string(*default_text);
  port.description = std::string(description);
  return port;
}

/// A required input: `InputPort<int>(kIn, "value added to the checksum")`.
template <typename T>
PortInfo InputPort(std::string_view name, std::string_view description) {
  return MakePort<T>(PortDirection::kInput, name, std::nullopt, description);
}
/// An input with a default given as text: `InputPort<double>(kSpeed, "2.0", "cruise speed")`.
template <typename T>
PortInfo InputPort(std::string_view name, std::string_view default_text,
                   std::string_view description) {
  return MakePort<T>(PortDirection::kInput, name, default_text, description);
}
/// An input that may be left out; reading it then gives no value (TryGet is nullopt).
template <typename T>
PortInfo OptionalInputPort(std::string_view name, std::string_view description) {
  PortInfo port = MakePort<T>(PortDirection::kInput, name, std::nullopt, description);
  port.optional = true;
  return port;
}
template <typename T>
PortInfo OutputPort(std::string_view name, std::string_view description) {
  return MakePort<T>(PortDirection::kOutput, name, std::nullopt, description);
}
/// An output with a default key: `OutputPort<Vec3>(kTarget, "{p_WT}", "...")`.
template <typename T>
PortInfo OutputPort(std::string_view name, std::string_view default_key,
                    std::string_view description) {
  return MakePort<T>(PortDirection::kOutput, name, default_key, description);
}
template <typename T>
PortInfo InOutPort(std::string_view name, std::string_view description) {
  return MakePort<T>(PortDirection::kInOut, name, std::nullopt, description);
}
template <typename T>
PortInfo InOutPort(std::string_view name, std::string_view default_text,
                   std::string_view description) {
  return MakePort<T>(PortDirection::kInOut, name, default_text, description);
}

/// "" when the port has no constraint, no default, a `{key}` default or one its constraint
/// admits; otherwise what is wrong with it. A default its own constraint rejects is a mistake
/// in the node type's Ports(): NodeFactory refuses to register it.
std::string DefaultViolation(const PortInfo& port);

/// True for "{key}" and "{=}": the port names a blackboard entry rather than a literal.
bool IsBlackboardReference(std::string_view text);
/// "key" from "{key}" (and the port's own name from "{=}").
std::string_view ReferencedKey(std::string_view text, std::string_view port_name);

}  // namespace talon::bt
