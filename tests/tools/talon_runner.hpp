#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace talon::tools::test {

/// What a run of the `talon` executable printed (stdout and stderr together) and its exit code.
struct CommandResult {
  int exit_code = -1;
  std::string output;
};

/// Runs a shell command line, its stderr merged into its stdout.
inline CommandResult RunCommand(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  CommandResult run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  std::size_t read = 0;
  while ((read = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    run.output.append(buffer.data(), read);
  }
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

/// Runs the built `talon` with `arguments`, as a user would from a shell.
inline CommandResult Talon(const std::string& arguments) {
  return RunCommand(std::string(TALON_EXECUTABLE) + " " + arguments);
}

}  // namespace talon::tools::test
