#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon check FILE... [--palette NODES.xml]`: validates trees against the registered
/// node types, the TreeNodesModel in each file and the palette; every BehaviorTree of a file is
/// checked, and the file must say which one runs (one tree, or main_tree_to_execute), as every
/// verb that runs it needs to know. A library of subtrees is checked through a file that
/// includes it. Exit 0 when all are valid; otherwise one `file:line:col: error: ...` line per
/// problem on stderr and exit 1.
void AddCheckVerb(CLI::App& app);

}  // namespace talon::tools
