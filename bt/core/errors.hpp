#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace talon::bt {

/// Where a problem sits in a tree file. Lines and columns count from 1; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  /// "file:line:col", the form compilers and editors jump to.
  std::string ToString() const;
};

/// One problem found while loading or validating a tree.
struct Diagnostic {
  SourceLocation location;
  std::string message;

  /// "file:line:col: error: message".
  std::string ToString() const;
};

/// A tree, its ports or its scripts are wrong: thrown while loading, before the first tick.
/// Carries every problem found, so `talon check` can report them all at once.
class LoadError : public std::runtime_error {
 public:
  explicit LoadError(std::vector<Diagnostic> diagnostics);
  LoadError(SourceLocation location, std::string message);

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// A port's value is wrong; thrown by node constructors while loading. The loader adds the
/// file, line and column of the attribute (and of `column_in_value` inside it, for scripts).
class PortValueError : public std::runtime_error {
 public:
  PortValueError(std::string port, std::string message, int column_in_value = 0)
      : std::runtime_error(std::move(message)),
        port_(std::move(port)),
        column_in_value_(column_in_value) {}
  const std::string& port() const { return port_; }
  int column_in_value() const { return column_in_value_; }

 private:
  std::string port_;
  int column_in_value_ = 0;
};

/// Something went wrong while ticking (a key never written, a synchronous node returning
/// RUNNING). The tree catches it, halts cleanly and returns FAILURE; the process goes on.
class RuntimeError : public std::runtime_error {
 public:
  explicit RuntimeError(const std::string& message) : std::runtime_error(message) {}
};

/// A run-time fault that stopped a tick: which node, and what went wrong.
struct TickError {
  int uid = 0;
  std::string path;
  std::string registration_id;
  std::string message;

  /// "node 'approach' (ApproachWhileInFrame, uid 7): message".
  std::string ToString() const;
};

/// A run-time fault attributed to the node where it happened.
class NodeRuntimeError : public RuntimeError {
 public:
  explicit NodeRuntimeError(TickError error)
      : RuntimeError(error.ToString()), error_(std::move(error)) {}
  const TickError& error() const { return error_; }

 private:
  TickError error_;
};

/// Returns the candidate closest to `word` by edit distance, or "" when none is close
/// enough to be a likely typo. Used for "did you mean ...?" hints.
std::string NearestName(const std::string& word, const std::vector<std::string>& candidates);

/// ", did you mean 'X'?" or "" (ready to append to a message).
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace talon::bt
