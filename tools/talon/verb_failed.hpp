#pragma once

#include <exception>

namespace talon::tools {

/// Thrown by a verb that has already told the user what went wrong; main exits with `code`.
struct VerbFailed : std::exception {
  explicit VerbFailed(int exit_code) : code(exit_code) {}
  const char* what() const noexcept override { return "verb failed"; }
  int code = 1;
};

}  // namespace talon::tools
