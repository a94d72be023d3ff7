#pragma once

#include <charconv>
#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace talon::bt {

/// How a port type is written as text in XML, and read back. Specialise it for a custom
/// port type:
///   template <> struct TextConversion<Vec3> {
///     static constexpr std::string_view kName = "Vec3";
///     static bool Parse(std::string_view text, Vec3& out, std::string& error);
///     static std::string Format(const Vec3& value);
///   };
/// Types without a specialisation can still live on the blackboard; they just cannot be
/// given as literals in XML.
template <typename T>
struct TextConversion;

/// Names for an enum port type, so XML can say `mode="SEARCH"`. Specialise:
///   template <> struct EnumNames<Mode> {
///     static constexpr std::pair<std::string_view, Mode> kValues[] = {{"SEARCH", Mode::kSearch}};
///   };
template <typename E>
struct EnumNames;

template <typename T>
concept HasTextConversion = requires(std::string_view text, T& out, std::string& error) {
  { TextConversion<T>::Parse(text, out, error) } -> std::same_as<bool>;
  { TextConversion<T>::Format(out) } -> std::same_as<std::string>;
};

template <typename E>
concept NamedEnum = std::is_enum_v<E> && requires {
  EnumNames<E>::kValues;
};

namespace detail {

std::string_view Trim(std::string_view text);
bool ParseBool(std::string_view text, bool& out, std::string& error);
bool ParseInt64(std::string_view text, std::int64_t& out, std::string& error);
bool ParseUInt64(std::string_view text, std::uint64_t& out, std::string& error);
bool ParseDouble(std::string_view text, double& out, std::string& error);
std::string FormatDouble(double value);
std::vector<std::string_view> SplitSemicolons(std::string_view text);

}  // namespace detail

template <>
struct TextConversion<bool> {
  static constexpr std::string_view kName = "bool";
  static bool Parse(std::string_view text, bool& out, std::string& error) {
    return detail::ParseBool(text, out, error);
  }
  static std::string Format(bool value) { return value ? "true" : "false"; }
};

template <>
struct TextConversion<std::string> {
  static constexpr std::string_view kName = "string";
  static bool Parse(std::string_view text, std::string& out, std::string&) {
    out.assign(text);
    return true;
  }
  static std::string Format(const std::string& value) { return value; }
};

template <>
struct TextConversion<double> {
  static constexpr std::string_view kName = "double";
  static bool Parse(std::string_view text, double& out, std::string& error) {
    return detail::ParseDouble(text, out, error);
  }
  static std::string Format(double value) { return detail::FormatDouble(value); }
};

template <>
struct TextConversion<float> {
  static constexpr std::string_view kName = "float";
  static bool Parse(std::string_view text, float& out, std::string& error) {
    double wide = 0.0;
    if (!detail::ParseDouble(text, wide, error)) return false;
    out = static_cast<float>(wide);
    return true;
  }
  static std::string Format(float value) { return detail::FormatDouble(value); }
};

template <std::signed_integral T>
requires(!std::same_as<T, bool> && !std::same_as<T, char>) struct TextConversion<T> {
  static constexpr std::string_view kName = sizeof(T) == 8 ? "int64" : "int";
  static bool Parse(std::string_view text, T& out, std::string& error) {
    std::int64_t wide = 0;
    if (!detail::ParseInt64(text, wide, error)) return false;
    if (!std::in_range<T>(wide)) {
      error = "'" + std::string(text) + "' is out of range for " + std::string(kName);
      return false;
    }
    out = static_cast<T>(wide);
    return true;
  }
  static std::string Format(T value) { return std::to_string(value); }
};

template <std::unsigned_integral T>
requires(!std::same_as<T, bool>) struct TextConversion<T> {
  static constexpr std::string_view kName = sizeof(T) == 8 ? "uint64" : "unsigned";
  static bool Parse(std::string_view text, T& out, std::string& error) {
    std::uint64_t wide = 0;
    if (!detail::ParseUInt64(text, wide, error)) return false;
    if (!std::in_range<T>(wide)) {
      error = "'" + std::string(text) + "' is out of range for " + std::string(kName);
      return false;
    }
    out = static_cast<T>(wide);
    return true;
  }
  static std::string Format(T value) { return std::to_string(value); }
};

template <NamedEnum E>
struct TextConversion<E> {
  static constexpr std::string_view kName = "enum";
  static bool Parse(std::string_view text, E& out, std::string& error) {
    const std::string_view trimmed = detail::Trim(text);
    std::string names;
    for (const auto& [name, value] : EnumNames<E>::kValues) {
      if (name == trimmed) {
        out = value;
        return true;
      }
      names += names.empty() ? "" : ", ";
      names += name;
    }
    std::int64_t number = 0;
    std::string ignored;
    if (detail::ParseInt64(trimmed, number, ignored)) {
      for (const auto& [name, value] : EnumNames<E>::kValues) {
        if (static_cast<std::int64_t>(value) == number) {
          out = value;
          return true;
        }
      }
    }
    error = "'" + std::string(text) + "' is not one of " + names;
    return false;
  }
  static std::string Format(E value) {
    for (const auto& [name, candidate] : EnumNames<E>::kValues) {
      if (candidate == value) return std::string(name);
    }
    return std::to_string(static_cast<std::int64_t>(value));
  }
};

/// `;`-separated vectors: "1;2;3".
template <typename T>
requires HasTextConversion<T>
struct TextConversion<std::vector<T>> {
  static constexpr std::string_view kName = "vector";
  static bool Parse(std::string_view text, std::vector<T>& out, std::string& error) {
    out.clear();
    if (detail::Trim(text).empty()) return true;
    for (std::string_view part : detail::SplitSemicolons(text)) {
      T element{};
      if (!TextConversion<T>::Parse(part, element, error)) return false;
      out.push_back(std::move(element));
    }
    return true;
  }
  static std::string Format(const std::vector<T>& values) {
    std::string text;
    for (const T& value : values) {
      if (!text.empty()) text += ';';
      text += TextConversion<T>::Format(value);
    }
    return text;
  }
};

}  // namespace talon::bt
