#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon nodes [TYPE...] [--palette OUT.xml] [--include-builtins]`: lists node types
/// with their ports and descriptions; writes a TreeNodesModel that Groot2 imports as a palette.
void AddNodesVerb(CLI::App& app);

}  // namespace talon::tools
