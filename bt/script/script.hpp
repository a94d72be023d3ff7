#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "bt/blackboard/blackboard.hpp"
#include "bt/script/script_enums.hpp"

namespace talon::bt {

namespace script_detail {
struct Program;
}  // namespace script_detail

/// A compiled script of the BehaviorTree.CPP 4.x scripting language, as used by `Script`,
/// `ScriptCondition` and the `_skipIf`/`_onSuccess`/... attributes. Compiling parses the
/// code and resolves every blackboard name to its entry, so executing looks up no strings
/// and, for numeric scripts, allocates nothing. Copies share one immutable program.
///
/// Value rules follow BT.CPP: integer literals are int64, arithmetic gives double,
/// comparisons and logic give 1.0/0.0, and assigning to an entry that already holds a value
/// converts the result to that value's type (see bt/script/README.md).
class Script {
 public:
  /// The empty script: Execute() does nothing, ExecuteAsCondition() throws RuntimeError.
  Script();

  /// Parses `code` and resolves every blackboard name it uses through `scope.Resolve(name)`
  /// now, at load time (the script keeps pointers to the entries, so `scope` and its
  /// parents must outlive it). Names in `enums` become constants. Throws ScriptSyntaxError.
  static Script Compile(std::string_view code, Blackboard& scope, const ScriptEnums& enums);

  /// Runs the statements in order and returns the value of the last one (empty for an
  /// empty script). Throws RuntimeError, naming the variable, for reading an entry never
  /// written, `=` on an entry never written, type errors and a fraction stored into an
  /// integer entry.
  Value Execute() const;

  /// Execute(), then the result as a bool: numbers are true when non-zero; a string, or an
  /// empty script, is a RuntimeError.
  bool ExecuteAsCondition() const;

  /// True when the code holds no statement ("", "  ", ";").
  bool empty() const;
  /// The source text, as given to Compile.
  const std::string& code() const;

 private:
  explicit Script(std::shared_ptr<const script_detail::Program> program);

  std::shared_ptr<const script_detail::Program> program_;
};

}  // namespace talon::bt
