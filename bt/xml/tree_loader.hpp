#pragma once

#include <string>
#include <vector>

#include "bt/core/node_factory.hpp"
#include "bt/core/tree.hpp"
#include "bt/xml/load_options.hpp"

namespace talon::bt {

/// Loads BehaviorTree.CPP v4 XML into ticking trees:
///   NodeFactory factory;                       // built-ins registered
///   factory.Register<MyAction>("MyAction");
///   Tree tree = TreeLoader(factory).LoadFile("trees/mission.xml");
///   while (tree.TickOnce(now_s) == NodeStatus::kRunning) { ... }
/// Every problem is a LoadError with file:line:col, thrown before the first tick. The factory
/// must outlive the trees it builds: their nodes point at its manifests (ports, defaults).
class TreeLoader {
 public:
  explicit TreeLoader(const NodeFactory& factory) : factory_(factory) {}

  Tree LoadFile(const std::string& path, const LoadOptions& options = {}) const;
  Tree LoadText(std::string xml, const LoadOptions& options = {},
                std::string file_name = "<string>") const;

  /// Checks every BehaviorTree of the file (and its includes), not only the main one, and
  /// that the main tree is known: several trees and no main_tree_to_execute is a problem, as
  /// it is for LoadFile. Returns every problem found; empty when the file is valid.
  std::vector<Diagnostic> CheckFile(const std::string& path, const LoadOptions& options) const;

 private:
  const NodeFactory& factory_;
};

/// Registers the node types of a palette file's <TreeNodesModel> (types without an
/// implementation, for `talon check --palette`). Throws LoadError.
void LoadPalette(const std::string& path, NodeFactory& factory);

}  // namespace talon::bt
