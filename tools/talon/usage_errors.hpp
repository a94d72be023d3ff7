#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds a finiteness check to every floating-point option of `app` and of its verbs, however
/// deep: `inf` and `nan` parse as doubles but are no rate, time or length, and would otherwise
/// reach the libraries as if they were. Call it once every verb's options are declared.
void RequireFiniteNumbers(CLI::App& app);

/// For an option that must be 0 or more, in place of CLI11's NonNegativeNumber, whose message
/// prints the largest double in full ("not in range 0.000000 to 17976931348623157...").
CLI::Validator NotNegative();

/// How `talon` ends on a CLI11 parse error: --help and --version print and exit 0; any other
/// error (an unknown option, a value that does not convert or is out of range, a missing verb
/// or argument) prints one line, "talon VERB: what is wrong (talon VERB --help)", on stderr
/// and exits 2, the code the README documents for bad usage. `command` names `app` in that
/// line ("talon", "talon campaign").
int ExitOnUsageError(const CLI::App& app, const CLI::ParseError& error, const std::string& command);

}  // namespace talon::tools
