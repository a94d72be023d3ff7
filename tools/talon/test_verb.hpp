#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon test FILE_OR_DIR... [-j N] [--tree FILE] [--seed N]`: flies the tree on every
/// scenario given (a directory stands for its *.xml files, sorted) and checks each mission
/// against the scenario's `<expect>` elements. Prints `PASS name (...)` or `FAIL name: why`
/// per scenario in the order given, then `N passed, N failed`. Exit 0 when all pass, 1 when
/// any fails, 2 on bad input (a missing file, a scenario that does not load or has no
/// `<expect>`, a tree that does not load).
void AddTestVerb(CLI::App& app);

}  // namespace talon::tools
