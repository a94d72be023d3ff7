// Fuzzes the script language: the lexer and parser (Script::Compile) and, when the code
// compiles, the evaluator on a blackboard holding one entry of each common type. A
// ScriptSyntaxError (compiling) or a RuntimeError (executing) is the expected rejection;
// anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "bt/blackboard/blackboard.hpp"
#include "bt/core/errors.hpp"
#include "bt/script/script.hpp"
#include "bt/script/script_enums.hpp"
#include "bt/script/script_syntax_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const talon::bt::ScriptEnums enums = {{"RED", 0}, {"GREEN", 1}, {"WHITE", 2}};
  // A fresh board per input: scripts write to it, and one input must not steer the next.
  const std::shared_ptr<talon::bt::Blackboard> board = talon::bt::Blackboard::Create();
  board->Set("i", std::int64_t{3});
  board->Set("d", 2.5);
  board->Set("b", true);
  board->Set("s", std::string("text"));
  const std::string_view code(reinterpret_cast<const char*>(data), size);
  try {
    const talon::bt::Script script = talon::bt::Script::Compile(code, *board, enums);
    script.Execute();
  } catch (const talon::bt::ScriptSyntaxError&) {
  } catch (const talon::bt::RuntimeError&) {
  }
  return 0;
}
