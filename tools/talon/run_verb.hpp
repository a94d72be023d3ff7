#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon run --tree FILE --scenario FILE [--seed N] [--trace OUT.jsonl]
/// [--summary OUT.json] [--video OUT.mp4] [--realtime]`: flies the tree in the simulator,
/// prints a progress line on a terminal and a one-line summary at the end. Bad input (a tree
/// that fails `talon check`, a scenario that fails validation, an unwritable output) stops
/// before take-off with a message and exit 2; exit 0 on success, 1 otherwise.
void AddRunVerb(CLI::App& app);

}  // namespace talon::tools
