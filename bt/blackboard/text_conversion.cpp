#include "bt/blackboard/text_conversion.hpp"

#include <cmath>
#include <cstdio>

namespace talon::bt::detail {

std::string_view Trim(std::string_view text) {
  // A plain loop: find_first_not_of searches its set with memchr once per character, and
  // every port binding is trimmed while loading.
  auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  std::size_t first = 0;
  while (first < text.size() && is_space(text[first]))
    ++first;
  std::size_t last = text.size();
  while (last > first && is_space(text[last - 1]))
    --last;
  return text.substr(first, last - first);
}

bool ParseBool(std::string_view text, bool& out, std::string& error) {
  const std::string_view trimmed = Trim(text);
  if (trimmed == "true" || trimmed == "True" || trimmed == "TRUE" || trimmed == "1") {
    out = true;
    return true;
  }
  if (trimmed == "false" || trimmed == "False" || trimmed == "FALSE" || trimmed == "0") {
    out = false;
    return true;
  }
  error = "'" + std::string(text) + "' is not a bool (expected true or false)";
  return false;
}

bool ParseInt64(std::string_view text, std::int64_t& out, std::string& error) {
  std::string_view trimmed = Trim(text);
  if (!trimmed.empty() && trimmed.front() == '+') trimmed.remove_prefix(1);
  int base = 10;
  bool negative = false;
  std::string_view digits = trimmed;
  if (digits.size() > 2 && (digits.substr(0, 2) == "0x" || digits.substr(0, 2) == "0X")) {
    base = 16;
    digits.remove_prefix(2);
  } else if (digits.size() > 3 && (digits.substr(0, 3) == "-0x" || digits.substr(0, 3) == "-0X")) {
    base = 16;
    negative = true;
    digits.remove_prefix(3);
  }
  std::int64_t value = 0;
  const auto [end, code] =
      std::from_chars(digits.data(), digits.data() + digits.size(), value, base);
  if (digits.empty() || code != std::errc() || end != digits.data() + digits.size()) {
    error = "'" + std::string(text) + "' is not an integer";
    return false;
  }
  out = negative ? -value : value;
  return true;
}

bool ParseUInt64(std::string_view text, std::uint64_t& out, std::string& error) {
  const std::string_view trimmed = Trim(text);
  std::uint64_t value = 0;
  const auto [end, code] = std::from_chars(trimmed.data(), trimmed.data() + trimmed.size(), value);
  if (trimmed.empty() || code != std::errc() || end != trimmed.data() + trimmed.size()) {
    error = "'" + std::string(text) + "' is not a non-negative integer";
    return false;
  }
  out = value;
  return true;
}

bool ParseDouble(std::string_view text, double& out, std::string& error) {
  std::string_view trimmed = Trim(text);
  if (!trimmed.empty() && trimmed.front() == '+') trimmed.remove_prefix(1);
  double value = 0.0;
  const auto [end, code] = std::from_chars(trimmed.data(), trimmed.data() + trimmed.size(), value);
  if (trimmed.empty() || code != std::errc() || end != trimmed.data() + trimmed.size()) {
    error = "'" + std::string(text) + "' is not a number";
    return false;
  }
  out = value;
  return true;
}

std::string FormatDouble(double value) {
  // Shortest text that reads back to the same double, so traces round-trip exactly.
  char buffer[32];
  const auto [end, code] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (code != std::errc()) return std::to_string(value);
  return std::string(buffer, end);
}

std::vector<std::string_view> SplitSemicolons(std::string_view text) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (true) {
    const size_t end = text.find(';', start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return parts;
}

}  // namespace talon::bt::detail
