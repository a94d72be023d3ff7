#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "bt/blackboard/text_conversion.hpp"

namespace talon::bt {

/// What scripts and traces may do with a value: numbers take part in arithmetic,
/// strings in concatenation; kOther values are moved around but never inspected.
enum class ValueKind : std::uint8_t { kOther, kBool, kInteger, kReal, kString };

/// Everything the engine needs to know about one C++ type that lives on a blackboard.
/// One constant instance per type (see TypeOf), so comparing pointers compares types.
struct TypeInfo {
  std::string_view name;
  ValueKind kind = ValueKind::kOther;
  std::size_t size = 0;
  std::size_t align = 0;
  void (*copy_construct)(void* destination, const void* source) = nullptr;
  void (*copy_assign)(void* destination, const void* source) = nullptr;
  void (*move_construct)(void* destination, void* source) = nullptr;
  void (*destroy)(void* object) = nullptr;
  void (*default_construct)(void* destination) = nullptr;
  /// Parses text into an existing object; nullptr when the type has no text form.
  bool (*parse)(std::string_view text, void* object, std::string& error) = nullptr;
  /// Text form for traces and string ports; nullptr when the type has none.
  std::string (*format)(const void* object) = nullptr;
  /// Numeric view of bool, integer, floating-point and enum types.
  bool (*to_double)(const void* object, double& out) = nullptr;
  /// Stores a number into an existing object; false when it is not representable
  /// (a fraction into an integer, a value out of range).
  bool (*from_double)(double value, void* object) = nullptr;
};

namespace detail {

template <typename T>
constexpr std::string_view PrettyTypeName() {
  // "... [with T = Name; ...]" from g++'s __PRETTY_FUNCTION__.
  std::string_view text = __PRETTY_FUNCTION__;
  const std::size_t start = text.find("T = ");
  if (start == std::string_view::npos) return "unknown";
  text.remove_prefix(start + 4);
  const std::size_t end = text.find_first_of(";]");
  return text.substr(0, end);
}

template <typename T>
constexpr ValueKind KindOf() {
  if constexpr (std::is_same_v<T, bool>) {
    return ValueKind::kBool;
  } else if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) {
    return ValueKind::kInteger;
  } else if constexpr (std::is_floating_point_v<T>) {
    return ValueKind::kReal;
  } else if constexpr (std::is_same_v<T, std::string>) {
    return ValueKind::kString;
  } else {
    return ValueKind::kOther;
  }
}

template <typename T>
bool FromDouble(double value, void* object) {
  if constexpr (std::is_same_v<T, bool>) {
    *static_cast<T*>(object) = value != 0.0;
    return true;
  } else if constexpr (std::is_floating_point_v<T>) {
    *static_cast<T*>(object) = static_cast<T>(value);
    return true;
  } else {
    using Underlying = typename std::conditional_t<std::is_enum_v<T>, std::underlying_type<T>,
                                                   std::type_identity<T>>::type;
    if (!std::isfinite(value) || std::trunc(value) != value) return false;
    if (value < static_cast<double>(std::numeric_limits<Underlying>::lowest()) ||
        value > static_cast<double>(std::numeric_limits<Underlying>::max())) {
      return false;
    }
    *static_cast<T*>(object) = static_cast<T>(static_cast<Underlying>(value));
    return true;
  }
}

template <typename T>
constexpr TypeInfo MakeTypeInfo() {
  TypeInfo info;
  if constexpr (requires { TextConversion<T>::kName; }) {
    info.name = TextConversion<T>::kName;
  } else {
    info.name = PrettyTypeName<T>();
  }
  info.kind = KindOf<T>();
  info.size = sizeof(T);
  info.align = alignof(T);
  info.copy_construct = [](void* destination, const void* source) {
    new (destination) T(*static_cast<const T*>(source));
  };
  info.copy_assign = [](void* destination, const void* source) {
    *static_cast<T*>(destination) = *static_cast<const T*>(source);
  };
  info.move_construct = [](void* destination, void* source) {
    new (destination) T(std::move(*static_cast<T*>(source)));
  };
  info.destroy = [](void* object) { static_cast<T*>(object)->~T(); };
  if constexpr (std::is_default_constructible_v<T>) {
    info.default_construct = [](void* destination) { new (destination) T(); };
  }
  if constexpr (HasTextConversion<T>) {
    info.parse = [](std::string_view text, void* object, std::string& error) {
      return TextConversion<T>::Parse(text, *static_cast<T*>(object), error);
    };
    info.format = [](const void* object) {
      return TextConversion<T>::Format(*static_cast<const T*>(object));
    };
  }
  if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
    info.to_double = [](const void* object, double& out) {
      out = static_cast<double>(*static_cast<const T*>(object));
      return true;
    };
    info.from_double = &FromDouble<T>;
  }
  return info;
}

template <typename T>
inline constexpr TypeInfo kTypeInfo = MakeTypeInfo<T>();

}  // namespace detail

/// The one TypeInfo of T.
template <typename T>
constexpr const TypeInfo& TypeOf() {
  return detail::kTypeInfo<std::remove_cvref_t<T>>;
}

}  // namespace talon::bt
