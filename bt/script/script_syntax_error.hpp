#pragma once

#include <stdexcept>
#include <string>

namespace talon::bt {

/// A script that does not parse, thrown by Script::Compile while the tree loads. The XML
/// loader adds file, line and attribute; this error carries the column inside the code.
class ScriptSyntaxError : public std::runtime_error {
 public:
  /// `column` counts from 1 inside the code string; `message` says what was expected.
  ScriptSyntaxError(int column, std::string message);

  /// 1-based column of the offending character (one past the end for "unexpected end").
  int column() const { return column_; }
  /// The message without the column ("expected an expression after '+'").
  const std::string& detail() const { return detail_; }

 private:
  int column_ = 0;
  std::string detail_;
};

}  // namespace talon::bt
