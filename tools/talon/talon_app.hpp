#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Gives `app` what `talon` has before its verbs: the description, --version and the rule that
/// a verb is required. Both executables (`talon` and `libexec/talon-heavy`, tools/README.md)
/// start from it, so that they parse and print alike.
void ConfigureTalonApp(CLI::App& app);

/// Parses the command line, runs the chosen verb and returns the exit code: 0 ok, 1 failure
/// (a message on stderr), 2 bad usage (one line, ExitOnUsageError). Call it once every verb of
/// `app` is added.
int RunTalonApp(CLI::App& app, int argc, char** argv);

}  // namespace talon::tools
