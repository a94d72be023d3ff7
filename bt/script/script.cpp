#include "bt/script/script.hpp"

#include "bt/core/errors.hpp"
#include "bt/script/script_evaluator.hpp"
#include "bt/script/script_operators.hpp"
#include "bt/script/script_parser.hpp"
#include "bt/script/script_program.hpp"

namespace talon::bt {

using script_detail::Scalar;

namespace {

// The one program of every default-constructed Script, so copies never allocate.
const std::shared_ptr<const script_detail::Program>& EmptyProgram() {
  static const auto program = std::make_shared<const script_detail::Program>();
  return program;
}

// Scalar results avoid building a Value, so numeric conditions stay allocation-free.
bool RunAll(const script_detail::Program& program, Scalar& last) {
  bool any = false;
  for (const std::int32_t statement : program.statements) {
    last = script_detail::Evaluate(program, statement);
    any = true;
  }
  return any;
}

}  // namespace

Script::Script() : program_(EmptyProgram()) {}

Script::Script(std::shared_ptr<const script_detail::Program> program)
    : program_(std::move(program)) {}

Script Script::Compile(std::string_view code, Blackboard& scope, const ScriptEnums& enums) {
  return Script(
      std::make_shared<const script_detail::Program>(script_detail::Parse(code, scope, enums)));
}

Value Script::Execute() const {
  Scalar last;
  if (!RunAll(*program_, last)) return Value();
  return script_detail::ToValue(std::move(last));
}

bool Script::ExecuteAsCondition() const {
  Scalar last;
  if (!RunAll(*program_, last)) {
    throw RuntimeError("an empty script has no value to use as a condition");
  }
  if (last.type == Scalar::Type::kString) {
    script_detail::ThrowRuntime(*program_, 0,
                                "the result is the string '" + last.text() +
                                    "', which is not a condition (want a number or a bool)");
  }
  return last.Number() != 0.0;
}

bool Script::empty() const {
  return program_->statements.empty();
}

const std::string& Script::code() const {
  return program_->code;
}

}  // namespace talon::bt
