// Syntax errors (with their column) and run-time errors (with the variable they concern).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "bt/core/errors.hpp"
#include "bt/script/script.hpp"
#include "bt/script/script_syntax_error.hpp"

namespace talon::bt {
namespace {

struct SyntaxCase {
  std::string code;
  int column;
  std::string message_part;
};

class ScriptErrors : public ::testing::Test {
 protected:
  // The syntax error of `code`; fails the test when it compiles.
  ScriptSyntaxError CompileError(const std::string& code) {
    try {
      Script::Compile(code, *board_, enums_);
    } catch (const ScriptSyntaxError& error) {
      return error;
    }
    ADD_FAILURE() << "'" << code << "' compiled";
    return ScriptSyntaxError(0, "compiled");
  }
  // The run-time error message of `code`; fails the test when it runs.
  std::string RunError(const std::string& code) {
    const Script script = Script::Compile(code, *board_, enums_);
    try {
      script.Execute();
    } catch (const RuntimeError& error) {
      return error.what();
    }
    ADD_FAILURE() << "'" << code << "' ran without error";
    return "";
  }

  std::shared_ptr<Blackboard> board_ = Blackboard::Create();
  ScriptEnums enums_ = {{"RED", 0}};
};

TEST_F(ScriptErrors, SyntaxErrorsGiveTheColumnAndWhatWasExpected) {
  const std::vector<SyntaxCase> cases = {
      {"x := 1 +", 9, "expected an expression after '+', found the end of the script"},
      {"x := 1 + * 2", 10, "expected an expression after '+', found '*'"},
      {"x := ", 6, "expected an expression after ':='"},
      {"'abc", 1, "unterminated string"},
      {"x := \"ab", 6, "unterminated string"},
      {"x := 3 # 4", 8, "unknown character '#'"},
      {"x := $", 6, "unknown character '$'"},
      {"n + 1 = 3", 7, "'=' is assignment and its left side is not a name; did you mean '=='?"},
      {"x == 1 = 2", 8, "did you mean '=='?"},
      {"1 := 2", 3, "the left side of ':=' must be a blackboard name"},
      {"-a += 2", 4, "the left side of '+=' must be a blackboard name"},
      {"(1 + 2", 7, "expected ')' to close the '(' at column 1, found the end of the script"},
      {"x := ()", 7, "expected an expression after '(', found ')'"},
      {"1 ? 2", 6, "expected ':' to go with the '?' at column 3"},
      {"1 ? : 2", 5, "expected an expression after '?', found ':'"},
      {"1 ? 2 :", 8, "expected an expression after ':'"},
      {"a b", 3, "expected ';' or the end of the script after a statement, found the name 'b'"},
      {"a := 1 2", 8, "found the number 2"},
      {")", 1, "expected an expression, found ')'"},
      {"!", 2, "expected an expression after '!', found the end of the script"},
      {"a &= 1", 4, "expected an expression after '&', found '='"},
      {"n < <", 5, "expected an expression after '<', found '<'"},
      {"x := 3abc", 7, "invalid suffix 'abc' on number '3'"},
      {"0x", 3, "expected hex digits after '0x'"},
      {"x := 3.", 8, "expected a digit after the '.' of a number"},
      {"x := .5", 6, "a number needs a digit before '.'"},
      {"@ := 1", 1, "expected a name after '@'"},
      {"RED := 1", 1, "'RED' is an enum constant and cannot be assigned"},
      {"99999999999999999999", 1, "does not fit in 64 bits"},
      {"x := 1;; y := ", 15, "expected an expression after ':='"},
  };
  for (const SyntaxCase& expected : cases) {
    const ScriptSyntaxError error = CompileError(expected.code);
    EXPECT_EQ(error.column(), expected.column) << expected.code << ": " << error.detail();
    EXPECT_NE(error.detail().find(expected.message_part), std::string::npos)
        << expected.code << ": got \"" << error.detail() << "\", want \"" << expected.message_part
        << "\"";
  }
}

TEST_F(ScriptErrors, SyntaxErrorWhatCarriesTheColumn) {
  const ScriptSyntaxError error = CompileError("a +");
  EXPECT_EQ(std::string(error.what()),
            "column 4: expected an expression after '+', found the end of the script");
}

TEST_F(ScriptErrors, DeepNestingIsASyntaxErrorNotACrash) {
  const std::string code = std::string(5000, '(') + "1" + std::string(5000, ')');
  EXPECT_NE(CompileError(code).detail().find("nested too deeply"), std::string::npos);
  EXPECT_NE(CompileError(std::string(5000, '-') + "1").detail().find("nested too deeply"),
            std::string::npos);
  std::string chain;
  for (int i = 0; i < 5000; ++i)
    chain += "a := ";
  EXPECT_NE(CompileError(chain + "1").detail().find("nested too deeply"), std::string::npos);
}

TEST_F(ScriptErrors, AVeryLongExpressionIsASyntaxErrorNotADeepRecursion) {
  std::string sum = "1";
  for (int i = 0; i < 5000; ++i)
    sum += " + 1";
  EXPECT_NE(CompileError(sum).detail().find("expression too long"), std::string::npos);
  std::string fine = "1";
  for (int i = 0; i < 500; ++i)
    fine += " + 1";
  EXPECT_EQ(*Script::Compile(fine, *board_, enums_).Execute().TryGet<double>(), 501.0);
}

TEST_F(ScriptErrors, ASyntaxErrorCreatesNoEntries) {
  CompileError("created := other +");
  EXPECT_EQ(board_->Find("created"), nullptr);
  EXPECT_EQ(board_->Find("other"), nullptr);
}

TEST_F(ScriptErrors, ReadingAnEntryNeverWritten) {
  const std::string message = RunError("y + 1");
  EXPECT_NE(message.find("blackboard entry 'y' was never written"), std::string::npos) << message;
  EXPECT_NE(message.find("script `y + 1`"), std::string::npos) << message;
}

TEST_F(ScriptErrors, AMisspelledNameSuggestsAWrittenOne) {
  board_->Set("count", std::int64_t{1});
  const std::string message = RunError("cuont + 1");
  EXPECT_NE(message.find("'cuont' was never written; did you mean 'count'?"), std::string::npos)
      << message;
  EXPECT_EQ(RunError("zzz + 1").find("did you mean"), std::string::npos);
}

TEST_F(ScriptErrors, PlainAssignToAnEntryNeverWritten) {
  const std::string message = RunError("z = (k := 1)");
  EXPECT_NE(message.find("'z' does not exist yet; use ':=' to create it"), std::string::npos)
      << message;
  // Checked before the right side runs.
  EXPECT_FALSE(board_->Resolve("k").has_value());
}

TEST_F(ScriptErrors, CompoundAssignToAnEntryNeverWritten) {
  for (const char* code : {"q += 1", "q -= 1", "q *= 2", "q /= 2"}) {
    const std::string message = RunError(code);
    EXPECT_NE(message.find("'q' was never written"), std::string::npos) << message;
  }
}

TEST_F(ScriptErrors, TypeErrors) {
  board_->Set("s", std::string("text"));
  EXPECT_NE(RunError("s + 1").find("'+' cannot take a string and an integer; use '..'"),
            std::string::npos);
  EXPECT_NE(RunError("s * 2").find("'*' cannot take a string and an integer"), std::string::npos);
  EXPECT_NE(RunError("'a' - 'b'").find("'-' cannot take a string and a string"), std::string::npos);
  EXPECT_NE(RunError("s && 1").find("'&&'"), std::string::npos);
  EXPECT_NE(RunError("-s").find("'-' needs a number, got the string 'text'"), std::string::npos);
  EXPECT_NE(RunError("!s").find("'!' needs a number"), std::string::npos);
  EXPECT_NE(RunError("2.5 & 1").find("'&' needs integer operands, got 2.5"), std::string::npos);
  EXPECT_NE(RunError("1 | 0.5").find("'|' needs integer operands"), std::string::npos);
  EXPECT_NE(RunError("~0.5").find("'~' needs integer operands"), std::string::npos);
  EXPECT_NE(RunError("s < 3").find("cannot compare the string 'text' with a number"),
            std::string::npos);
  EXPECT_NE(RunError("n := 1; n += 'x'").find("'+' cannot take an integer and a string"),
            std::string::npos);
  EXPECT_NE(RunError("s -= 1").find("'-' cannot take a string and an integer"), std::string::npos);
}

TEST_F(ScriptErrors, RunTimeErrorsGiveTheColumnOfTheOperatorOrName) {
  EXPECT_NE(RunError("a := 1; b := 'x'; a + b * 2")
                .find("script `a := 1; b := 'x'; a + b * 2` at column 25: '*' cannot take"),
            std::string::npos);
  EXPECT_NE(RunError("a := 1; 0 < a < 'x'").find("at column 15: cannot compare the string 'x'"),
            std::string::npos);
  EXPECT_NE(RunError("1 + missing").find("at column 5: blackboard entry 'missing'"),
            std::string::npos);
}

TEST_F(ScriptErrors, StoringTheWrongTypeNamesTheEntry) {
  board_->Set("label", std::string("a"));
  const std::string message = RunError("label := 2");
  EXPECT_NE(message.find("cannot store 2 in blackboard entry 'label' of type string"),
            std::string::npos)
      << message;
  board_->Set("count", std::int64_t{1});
  EXPECT_NE(RunError("count := 'many'").find("entry 'count' of type int64"), std::string::npos);
  EXPECT_NE(RunError("count := 1e300").find("out of range for int64"), std::string::npos);
}

TEST_F(ScriptErrors, ReadingANonScalarEntryNamesIt) {
  board_->Set("waypoints", std::vector<double>{1.0, 2.0});
  const std::string message = RunError("waypoints + 1");
  EXPECT_NE(message.find("blackboard entry 'waypoints' holds a vector"), std::string::npos)
      << message;
  EXPECT_NE(RunError("waypoints := 3").find("'waypoints'"), std::string::npos);
}

TEST_F(ScriptErrors, ConditionsMustBeNumbers) {
  board_->Set("s", std::string("text"));
  const Script text = Script::Compile("s", *board_, enums_);
  try {
    text.ExecuteAsCondition();
    FAIL() << "a string is not a condition";
  } catch (const RuntimeError& error) {
    EXPECT_NE(std::string(error.what()).find("the string 'text'"), std::string::npos);
  }
  EXPECT_THROW(Script().ExecuteAsCondition(), RuntimeError);
  EXPECT_THROW(Script::Compile(" ; ", *board_, enums_).ExecuteAsCondition(), RuntimeError);
}

TEST_F(ScriptErrors, AFailedStatementStopsTheScript) {
  board_->Set("n", std::int64_t{0});
  RunError("n := 1; missing + 1; n := 2");
  EXPECT_EQ(board_->Get<std::int64_t>("n"), 1);
}

}  // namespace
}  // namespace talon::bt
