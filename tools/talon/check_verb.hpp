#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon check FILE... [--palette NODES.xml]`: validates trees against the registered
/// node types, the TreeNodesModel in each file and the palette; every BehaviorTree of a file is
/// checked, and a file of trees without a main one passes as a library of subtrees. Exit 0
/// when all are valid;
/// otherwise one `file:line:col: error: ...` line per problem on stderr and exit 1.
void AddCheckVerb(CLI::App& app);

}  // namespace talon::tools
