#pragma once

#include <string>

#include "bt/core/node_factory.hpp"

namespace talon::bt {

/// A `<root BTCPP_format="4"><TreeNodesModel>` document listing the factory's node types and
/// their ports, which Groot2 imports as its palette. Built-in engine types are left out
/// unless asked for, as Groot2 knows them.
std::string WritePalette(const NodeFactory& factory, bool include_builtins);

/// Escapes &, <, >, " and ' for XML text and attribute values.
std::string EscapeXml(std::string_view text);

}  // namespace talon::bt
