#pragma once

#include <array>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "bt/blackboard/blackboard.hpp"
#include "bt/core/errors.hpp"
#include "bt/core/node_kind.hpp"
#include "bt/core/port_info.hpp"
#include "bt/script/script_enums.hpp"

namespace talon::bt {

class TreeContext;
struct NodeConditions;

/// One port of one node instance, resolved while loading: either a blackboard entry or a
/// literal already converted to the port's type.
struct PortBinding {
  const PortInfo* port = nullptr;
  /// The text as written in the XML, or the port's default; it lives in the tree's arena or
  /// in the port's manifest, both of which outlive the node.
  std::string_view text;
  Entry* entry = nullptr;
  /// Set when the text is a literal and the port's type can be parsed.
  Value literal;
};

/// Everything the loader knows about one node instance. The tree owns it; the node keeps a
/// pointer, so names and paths are not copied per node.
struct NodeConfig {
  NodeConfig() = default;
  NodeConfig(const NodeConfig&) = delete;
  NodeConfig& operator=(const NodeConfig&) = delete;
  /// The bindings' memory is the tree's arena, which frees without destroying.
  ~NodeConfig() { std::destroy(ports.begin(), ports.end()); }

  int uid = 0;
  /// BehaviorTree.CPP's fullPath(): SubTree instance names joined with '/'. The text lives in
  /// the tree's arena.
  std::string_view path;
  /// The node type's manifest: registration ID, kind, declared ports.
  const struct NodeManifest* manifest = nullptr;
  /// What the node is (a stub stands in for an unimplemented type but keeps its kind).
  NodeKind kind = NodeKind::kAction;
  Blackboard* blackboard = nullptr;
  TreeContext* context = nullptr;
  const ScriptEnums* script_enums = nullptr;
  /// One binding per declared port, in the manifest's order; the memory is the tree's arena.
  std::span<PortBinding> ports;
  /// Pre- and post-condition scripts; null when the node has none, which is the fast path.
  std::shared_ptr<const NodeConditions> conditions;

  /// The binding of a declared port; nullptr when the node type has no such port.
  const std::string& registration_id() const;

  const PortBinding* FindPort(std::string_view port_name) const {
    for (const PortBinding& binding : ports) {
      if (binding.port->name == port_name) return &binding;
    }
    return nullptr;
  }
};

}  // namespace talon::bt
