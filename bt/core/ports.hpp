#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "bt/core/node_config.hpp"

namespace talon::bt {

namespace detail {
[[noreturn]] void ThrowUndeclaredPort(const NodeConfig& config, std::string_view port_name);
[[noreturn]] void ThrowPortReadError(const PortBinding& binding, const std::string& reason);
const PortBinding& FindBinding(const NodeConfig& config, std::string_view port_name);
}  // namespace detail

/// A node's handle on one input port, resolved while the tree loads: a literal is parsed
/// once, a `{key}` becomes a pointer to its entry. Reading looks up no string.
template <typename T>
class Input {
 public:
  Input(const NodeConfig& config, std::string_view port_name)
      : binding_(&detail::FindBinding(config, port_name)), entry_(binding_->entry) {
    // Literals were checked while loading; only what the blackboard holds is checked on read.
    if (entry_ != nullptr && !binding_->port->constraint.empty()) {
      constraint_ = &binding_->port->constraint;
    }
    if (entry_ != nullptr || binding_->literal.empty()) return;
    if (const T* parsed = binding_->literal.TryGet<T>()) {
      literal_ = *parsed;
      return;
    }
    // An untyped port (its literal kept as text) read as T, or a numeric literal read as
    // another numeric type.
    T value{};
    std::string error;
    if (!ConvertValue(binding_->literal, value, error)) {
      detail::ThrowPortReadError(*binding_, error);
    }
    literal_ = std::move(value);
  }

  /// The port's value; a RuntimeError naming the port when it cannot be read (an entry never
  /// written, a value that does not convert, a value its constraint rejects). The tree turns
  /// it into FAILURE.
  T Get() const {
    if (entry_ != nullptr) {
      if (const T* same = entry_->value().TryGet<T>()) {
        if (constraint_ != nullptr) CheckConstraint(*same);
        return *same;
      }
      T converted = GetConverted();
      if (constraint_ != nullptr) CheckConstraint(converted);
      return converted;
    }
    if (literal_) return *literal_;
    detail::ThrowPortReadError(*binding_, "the port has no value");
  }

  /// Like Get, but nullopt instead of an error.
  std::optional<T> TryGet() const {
    if (entry_ != nullptr) {
      T out{};
      std::string error;
      if (!entry_->Get(out, error)) return std::nullopt;
      if (constraint_ != nullptr && !Admits(out)) return std::nullopt;
      return out;
    }
    return literal_;
  }

  /// The value in place when it already is a T (a literal, or an entry holding a T); nullptr
  /// otherwise (then use TryGet, which converts). Reads without copying, and without checking
  /// the port's constraint: a node whose port has one reads it with Get or TryGet.
  const T* Peek() const {
    if (entry_ != nullptr) return entry_->value().template TryGet<T>();
    return literal_ ? &*literal_ : nullptr;
  }

  /// The entry behind a `{key}` port; nullptr for a literal.
  const Entry* entry() const { return entry_; }

 private:
  bool Admits(const T& value) const {
    // Numbers and text without building a Value, which may allocate, on every tick.
    if constexpr (std::is_arithmetic_v<T>) {
      if (constraint_->allowed.empty()) return constraint_->Admits(static_cast<double>(value));
    } else if constexpr (std::is_convertible_v<const T&, std::string_view>) {
      if (!constraint_->has_bounds()) return constraint_->Admits(std::string_view(value));
    }
    return constraint_->Admits(Value(value));
  }
  void CheckConstraint(const T& value) const {
    if (!Admits(value)) detail::ThrowPortReadError(*binding_, constraint_->Violation(Value(value)));
  }

  T GetConverted() const {
    T out{};
    std::string error;
    if (!entry_->Get(out, error)) detail::ThrowPortReadError(*binding_, error);
    return out;
  }

  const PortBinding* binding_ = nullptr;
  const Entry* entry_ = nullptr;
  /// Set only for a `{key}` port whose declaration has a constraint: the fast path stays one
  /// pointer test.
  const PortConstraint* constraint_ = nullptr;
  std::optional<T> literal_;
};

/// A node's handle on one output (or in/out) port. Writing to a port the tree left
/// unconnected does nothing: an output is something a tree may ignore.
template <typename T>
class Output {
 public:
  Output(const NodeConfig& config, std::string_view port_name)
      : entry_(detail::FindBinding(config, port_name).entry) {}

  void Set(const T& value) const {
    if (entry_ != nullptr) entry_->Set(value);
  }
  bool connected() const { return entry_ != nullptr; }
  Entry* entry() const { return entry_; }

 private:
  Entry* entry_ = nullptr;
};

}  // namespace talon::bt
