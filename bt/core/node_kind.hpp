#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace talon::bt {

/// The five kinds BehaviorTree.CPP's XML distinguishes; the explicit syntax names them
/// (`<Action ID=...>`, `<Control ID=...>`, ...).
enum class NodeKind : std::uint8_t { kAction, kCondition, kControl, kDecorator, kSubTree };

/// "Action", "Condition", "Control", "Decorator", "SubTree".
std::string_view ToString(NodeKind kind);
std::optional<NodeKind> ParseNodeKind(std::string_view text);

}  // namespace talon::bt
