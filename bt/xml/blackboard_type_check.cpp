#include "bt/xml/blackboard_type_check.hpp"

namespace talon::bt {
namespace {

bool LeavesTheKeyOpen(const PortInfo& port) {
  return port.type == nullptr || port.type == &TypeOf<std::string>();
}

std::string WithArticle(std::string_view type_name) {
  const bool vowel = !type_name.empty() && std::string_view("aeiouAEIOU").find(type_name.front()) !=
                                               std::string_view::npos;
  return (vowel ? "an " : "a ") + std::string(type_name);
}

std::string_view VerbOf(PortDirection direction) {
  switch (direction) {
    case PortDirection::kInput:
      return "reads";
    case PortDirection::kOutput:
      return "writes";
    case PortDirection::kInOut:
      return "reads and writes";
  }
  return "uses";
}

// "approach: ApproachWhileInFrame.target", with how the key was named when it is spelled
// differently from `key` (through a SubTree remap) or came from the port's default.
std::string Describe(const KeyUse& use, std::string_view key) {
  std::string text;
  if (!use.node_name.empty()) text += std::string(use.node_name) + ": ";
  text += std::string(use.node_type) + "." + use.port->name;
  if (ReferencedKey(use.reference, use.port->name) != key) {
    text += " as " + std::string(use.reference);
  }
  if (use.by_default) text += ", its default";
  return text;
}

}  // namespace

void BlackboardTypeCheck::GiveLiteral(const Entry& entry) {
  keys_.try_emplace(&entry);
}

std::optional<Diagnostic> BlackboardTypeCheck::Use(const Entry& entry, const KeyUse& use) {
  const auto [found, first] = keys_.try_emplace(&entry);
  KeyTyping& typing = found->second;
  if (first) {
    if (!LeavesTheKeyOpen(*use.port)) typing.typed_by = use;
    return std::nullopt;
  }
  if (!typing.typed_by || LeavesTheKeyOpen(*use.port)) return std::nullopt;
  const KeyUse& typed_by = *typing.typed_by;
  if (typed_by.port->type == use.port->type) return std::nullopt;
  const std::string_view key = ReferencedKey(use.reference, use.port->name);
  return Diagnostic{use.document->LocationOf(use.offset),
                    "blackboard key '" + std::string(key) + "' is " +
                        WithArticle(use.port->type->name) + " here (" + Describe(use, key) +
                        "), but " + typed_by.document->LocationOf(typed_by.offset).ToString() +
                        " " + std::string(VerbOf(typed_by.port->direction)) + " it as " +
                        std::string(typed_by.port->type->name) + " (" + Describe(typed_by, key) +
                        ")"};
}

}  // namespace talon::bt
