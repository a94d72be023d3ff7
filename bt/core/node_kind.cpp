#include "bt/core/node_kind.hpp"

namespace talon::bt {

std::string_view ToString(NodeKind kind) {
  switch (kind) {
    case NodeKind::kAction:
      return "Action";
    case NodeKind::kCondition:
      return "Condition";
    case NodeKind::kControl:
      return "Control";
    case NodeKind::kDecorator:
      return "Decorator";
    case NodeKind::kSubTree:
      return "SubTree";
  }
  return "Unknown";
}

std::optional<NodeKind> ParseNodeKind(std::string_view text) {
  if (text == "Action") return NodeKind::kAction;
  if (text == "Condition") return NodeKind::kCondition;
  if (text == "Control") return NodeKind::kControl;
  if (text == "Decorator") return NodeKind::kDecorator;
  if (text == "SubTree") return NodeKind::kSubTree;
  return std::nullopt;
}

}  // namespace talon::bt
