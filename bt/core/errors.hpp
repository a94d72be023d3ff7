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

/// Something went wrong while ticking (a key never written, a synchronous node returning
/// RUNNING). The tree catches it, halts cleanly and returns FAILURE; the process goes on.
class RuntimeError : public std::runtime_error {
 public:
  explicit RuntimeError(const std::string& message) : std::runtime_error(message) {}
};

/// Returns the candidate closest to `word` by edit distance, or "" when none is close
/// enough to be a likely typo. Used for "did you mean ...?" hints.
std::string NearestName(const std::string& word, const std::vector<std::string>& candidates);

/// ", did you mean 'X'?" or "" (ready to append to a message).
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace talon::bt
