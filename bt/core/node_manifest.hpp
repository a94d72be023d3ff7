#pragma once

#include <memory>
#include <string>

#include "bt/core/node_arena.hpp"
#include "bt/core/node_config.hpp"
#include "bt/core/tree_node.hpp"

namespace talon::bt {

/// Makes one node instance in the tree's arena; null for types known only from a
/// TreeNodesModel.
using NodeBuilder = NodePtr (*)(NodeArena& arena, std::string name, const NodeConfig& config);

/// Everything known about one node type: its kind, ports, how many children it takes,
/// what it does, and how to build it.
struct NodeManifest {
  std::string registration_id;
  NodeKind kind = NodeKind::kAction;
  PortList ports;
  /// The class comment: summary; SUCCESS, FAILURE, RUNNING; halting; units of its ports.
  std::string description;
  int min_children = 0;
  /// -1: no upper limit.
  int max_children = 0;
  NodeBuilder builder = nullptr;
  /// Where a TreeNodesModel declared it; empty for types registered in C++.
  SourceLocation declared_at;

  const PortInfo* FindPort(std::string_view name) const {
    for (const PortInfo& port : ports) {
      if (port.name == name) return &port;
    }
    return nullptr;
  }
};

inline const std::string& NodeConfig::registration_id() const {
  return manifest->registration_id;
}

/// Default child counts of a kind: controls take one or more, decorators exactly one,
/// leaves none.
inline void SetDefaultChildCounts(NodeManifest& manifest) {
  switch (manifest.kind) {
    case NodeKind::kControl:
      manifest.min_children = 1;
      manifest.max_children = -1;
      break;
    case NodeKind::kDecorator:
    case NodeKind::kSubTree:
      manifest.min_children = 1;
      manifest.max_children = 1;
      break;
    case NodeKind::kAction:
    case NodeKind::kCondition:
      manifest.min_children = 0;
      manifest.max_children = 0;
      break;
  }
}

}  // namespace talon::bt
