#pragma once

#include <stdexcept>
#include <string>

namespace talon::sim {

/// A scenario that cannot be loaded: the message reads "file:line: what is wrong; what was
/// expected" and, for a misspelt name, the nearest valid one.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& file, int line, const std::string& what)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + what),
        file_(file),
        line_(line) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_ = 0;
};

}  // namespace talon::sim
