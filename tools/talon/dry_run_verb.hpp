#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon dry-run FILE [--tree ID] [--ticks N] [--stub TYPE=STATUSES]... [--trace OUT]
/// [--tick-log OUT [--bb KEY]...]`: ticks a tree with scripted stubs standing in for every
/// leaf type without an implementation (and for the types named by --stub), printing the tree
/// with a status mark per node after each tick.
void AddDryRunVerb(CLI::App& app);

}  // namespace talon::tools
