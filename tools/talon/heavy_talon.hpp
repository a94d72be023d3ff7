#pragma once

namespace talon::tools {

/// Replaces this process by `libexec/talon-heavy` beside the running executable (found through
/// /proc/self/exe, so a symlink to `talon` works), with the same arguments, argv[0] included,
/// so that its help and messages name the command the user typed, and its exit code is ours.
/// Returns only when that fails, after one line on stderr, with exit code 1.
int ExecHeavyTalon(char** argv);

}  // namespace talon::tools
