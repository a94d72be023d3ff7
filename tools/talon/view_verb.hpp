#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon view TRACE.jsonl -o VIEW.html`: writes the self-contained viewer page; and
/// `talon view --tty TRACE.jsonl [--at SECONDS] [--follow NODE] [--uav K]`: prints the tree
/// with status marks at that mission time, or the followed node's status changes.
void AddViewVerb(CLI::App& app);

}  // namespace talon::tools
