#pragma once

#include <string>
#include <string_view>

#include "bt/core/node_factory.hpp"

namespace talon::bt {

/// A `<root BTCPP_format="4"><TreeNodesModel>` document listing the factory's node types and
/// their ports, which Groot2 imports as its palette. Built-in engine types are left out
/// unless asked for, as Groot2 knows them.
std::string WritePalette(const NodeFactory& factory, bool include_builtins);

/// A port's constraint goes in the model's <MetadataFields> as
/// `<Metadata constraint_speed_m_s="&gt; 0"/>`, which BehaviorTree.CPP ignores; LoadPalette
/// reads it back. Names stay plain [A-Za-z0-9_] so that any XML reader takes them.
inline constexpr std::string_view kConstraintMetadataPrefix = "constraint_";
std::string ConstraintMetadataKey(std::string_view port_name);

/// Escapes &, <, >, " and ' for XML text and attribute values.
std::string EscapeXml(std::string_view text);

}  // namespace talon::bt
