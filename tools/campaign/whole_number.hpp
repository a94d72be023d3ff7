// A whole number read from the whole of a piece of text, for the campaign's command-line values.
#pragma once

#include <charconv>
#include <string_view>
#include <system_error>

namespace talon::tools {

/// Reads `text` as a whole number into `value`: std::errc() when it is one, out of range when
/// it does not fit `T`, invalid_argument when it is empty or has anything but digits.
template <typename T>
std::errc ParseWholeNumber(std::string_view text, T& value) {
  if (text.empty()) return std::errc::invalid_argument;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc()) return error;
  return end == text.data() + text.size() ? std::errc() : std::errc::invalid_argument;
}

}  // namespace talon::tools
