#include "bt/core/port_constraint.hpp"

#include <algorithm>
#include <cmath>

#include "bt/blackboard/text_conversion.hpp"
#include "bt/core/errors.hpp"

namespace talon::bt {

bool PortConstraint::Admits(double value) const {
  if (!has_bounds()) return true;
  if (!std::isfinite(value)) return false;
  if (minimum && (minimum->exclusive ? value <= minimum->value : value < minimum->value)) {
    return false;
  }
  if (maximum && (maximum->exclusive ? value >= maximum->value : value > maximum->value)) {
    return false;
  }
  return true;
}

bool PortConstraint::Admits(std::string_view text) const {
  return allowed.empty() || std::find(allowed.begin(), allowed.end(), text) != allowed.end();
}

bool PortConstraint::Admits(const Value& value) const {
  if (empty() || value.empty()) return true;
  if (has_bounds() && (value.kind() == ValueKind::kInteger || value.kind() == ValueKind::kReal)) {
    double number = 0.0;
    if (value.ToDouble(number) && !Admits(number)) return false;
  }
  if (allowed.empty()) return true;
  if (const std::string* text = value.TryGet<std::string>()) return Admits(*text);
  return Admits(value.ToText());
}

std::string PortConstraint::ToString() const {
  std::string text;
  if (minimum) {
    text = std::string(minimum->exclusive ? "> " : ">= ") + detail::FormatDouble(minimum->value);
  }
  if (maximum) {
    text += std::string(text.empty() ? "" : " and ") + (maximum->exclusive ? "< " : "<= ") +
            detail::FormatDouble(maximum->value);
  }
  if (!allowed.empty()) {
    text += text.empty() ? "one of " : " and one of ";
    for (std::size_t i = 0; i < allowed.size(); ++i) {
      text += (i == 0 ? "'" : ", '") + allowed[i] + "'";
    }
  }
  return text;
}

std::string PortConstraint::Violation(const Value& value) const {
  double number = 0.0;
  // Said apart from the bounds, since "must be > 0, got inf" would read as a contradiction.
  const bool infinite_or_nan = has_bounds() && value.ToDouble(number) && !std::isfinite(number);
  const std::string* text = value.TryGet<std::string>();
  std::string message = "must be " + std::string(infinite_or_nan ? "a finite number " : "") +
                        ToString() + ", got " +
                        (text != nullptr ? "'" + *text + "'" : value.ToText());
  if (text != nullptr && !allowed.empty()) message += DidYouMean(*text, allowed);
  return message;
}

bool PortConstraint::Parse(std::string_view text, PortConstraint& out, std::string& error) {
  PortConstraint parsed;
  std::string_view rest = detail::Trim(text);
  // ToString writes the allowed values last, so their quotes may hold anything but "'".
  constexpr std::string_view kOneOf = "one of ";
  if (const std::size_t at = rest.find(kOneOf); at != std::string_view::npos) {
    std::string_view values = rest.substr(at + kOneOf.size());
    rest = detail::Trim(rest.substr(0, at));
    if (rest.ends_with(" and")) rest = detail::Trim(rest.substr(0, rest.size() - 4));
    while (!values.empty()) {
      const std::size_t close = values.size() > 1 ? values.find('\'', 1) : std::string_view::npos;
      if (values.front() != '\'' || close == std::string_view::npos) {
        error = "expected 'value' in \"" + std::string(text) + "\"";
        return false;
      }
      parsed.allowed.emplace_back(values.substr(1, close - 1));
      values = detail::Trim(values.substr(close + 1));
      if (values.starts_with(",")) values = detail::Trim(values.substr(1));
    }
  }
  while (!rest.empty()) {
    const std::size_t end = rest.find(" and ");
    const std::string_view clause = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 5);
    std::string_view op = clause.substr(0, clause.find(' '));
    double value = 0.0;
    std::string ignored;
    if (op.size() == clause.size() ||
        !detail::ParseDouble(clause.substr(op.size() + 1), value, ignored)) {
      error = "expected '> N', '>= N', '< N' or '<= N', got \"" + std::string(clause) + "\"";
      return false;
    }
    if (op == ">" || op == ">=") {
      parsed.minimum = Bound{value, op == ">"};
    } else if (op == "<" || op == "<=") {
      parsed.maximum = Bound{value, op == "<"};
    } else {
      error = "unknown comparison '" + std::string(op) + "' in \"" + std::string(text) + "\"";
      return false;
    }
  }
  out = std::move(parsed);
  return true;
}

}  // namespace talon::bt
