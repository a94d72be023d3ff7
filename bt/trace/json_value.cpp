#include "bt/trace/json_value.hpp"

#include <cmath>

namespace talon::bt {

nlohmann::json ValueToJson(const Value& value) {
  if (value.empty()) return nullptr;
  double number = 0.0;
  switch (value.kind()) {
    case ValueKind::kBool:
      value.ToDouble(number);
      return number != 0.0;
    case ValueKind::kInteger: {
      value.ToDouble(number);
      return static_cast<std::int64_t>(number);
    }
    case ValueKind::kReal:
      value.ToDouble(number);
      if (!std::isfinite(number)) return value.ToText();
      return number;
    case ValueKind::kString:
      return *static_cast<const std::string*>(value.data());
    case ValueKind::kOther:
      break;
  }
  if (value.type()->format != nullptr) return value.ToText();
  return nullptr;
}

nlohmann::json BlackboardEntryToJson(const Tree& tree, std::string_view qualified_key) {
  const std::size_t slash = qualified_key.rfind('/');
  const Blackboard* scope = &tree.root_blackboard();
  std::string_view key = qualified_key;
  if (slash != std::string_view::npos) {
    scope = tree.FindBlackboard(qualified_key.substr(0, slash));
    key = qualified_key.substr(slash + 1);
  }
  if (scope == nullptr) return nullptr;
  const Entry* entry = scope->Find(key);
  if (entry == nullptr) return nullptr;
  return ValueToJson(entry->value());
}

}  // namespace talon::bt
