// Grammar and precedence of the scripting language (bt/script/script_parser.hpp).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "bt/core/errors.hpp"
#include "bt/script/script.hpp"

namespace talon::bt {
namespace {

class ScriptGrammar : public ::testing::Test {
 protected:
  Value Run(std::string_view code) { return Script::Compile(code, *board_, enums_).Execute(); }
  double Real(std::string_view code) {
    const Value value = Run(code);
    const double* real = value.TryGet<double>();
    EXPECT_NE(real, nullptr) << code << " gave " << value.ToText() << ", not a double";
    return real ? *real : -12345.0;
  }
  std::int64_t Integer(std::string_view code) {
    const Value value = Run(code);
    const std::int64_t* integer = value.TryGet<std::int64_t>();
    EXPECT_NE(integer, nullptr) << code << " gave " << value.ToText() << ", not an integer";
    return integer ? *integer : -12345;
  }
  std::string Text(std::string_view code) {
    const Value value = Run(code);
    const std::string* text = value.TryGet<std::string>();
    EXPECT_NE(text, nullptr) << code << " gave " << value.ToText() << ", not a string";
    return text ? *text : "<not a string>";
  }

  std::shared_ptr<Blackboard> board_ = Blackboard::Create();
  ScriptEnums enums_;
};

TEST_F(ScriptGrammar, LiteralsKeepTheirTypes) {
  EXPECT_EQ(Integer("42"), 42);
  EXPECT_EQ(Integer("0x1F"), 31);
  EXPECT_EQ(Integer("0XfF"), 255);
  EXPECT_EQ(Real("3.5"), 3.5);
  EXPECT_EQ(Real("1e3"), 1000.0);
  EXPECT_EQ(Real("2.5E-1"), 0.25);
  EXPECT_EQ(Text("'single'"), "single");
  EXPECT_EQ(Text("\"double quoted\""), "double quoted");
  EXPECT_EQ(Text("''"), "");
  ASSERT_NE(Run("true").TryGet<bool>(), nullptr);
  EXPECT_TRUE(*Run("true").TryGet<bool>());
  EXPECT_FALSE(*Run("false").TryGet<bool>());
}

TEST_F(ScriptGrammar, EmptyScriptsAndSeparators) {
  EXPECT_TRUE(Script::Compile("", *board_, enums_).empty());
  EXPECT_TRUE(Script::Compile("  \n\t ", *board_, enums_).empty());
  EXPECT_TRUE(Script::Compile(";", *board_, enums_).empty());
  EXPECT_TRUE(Run("").empty());
  EXPECT_TRUE(Script().empty());
  EXPECT_TRUE(Script().Execute().empty());
  EXPECT_EQ(Script().code(), "");
  EXPECT_FALSE(Script::Compile("1", *board_, enums_).empty());
  // The value of a script is the value of its last statement; a trailing ';' is allowed.
  EXPECT_EQ(Integer("1; 2; 3;"), 3);
  EXPECT_EQ(Integer("a := 1;\nb := 2;\n a"), 1);
  EXPECT_EQ(Script::Compile("x := 1 ;", *board_, enums_).code(), "x := 1 ;");
}

TEST_F(ScriptGrammar, ArithmeticPrecedenceAndAssociativity) {
  EXPECT_EQ(Real("1 + 2 * 3"), 7.0);
  EXPECT_EQ(Real("(1 + 2) * 3"), 9.0);
  EXPECT_EQ(Real("10 - 4 - 3"), 3.0);  // left to right, not 10 - (4 - 3)
  EXPECT_EQ(Real("24 / 4 / 2"), 3.0);  // left to right
  EXPECT_EQ(Real("7 / 2"), 3.5);       // never integer division
  EXPECT_EQ(Real("2 * 3 - 8 / 4"), 4.0);
  EXPECT_EQ(Real("-2 * 3"), -6.0);
  EXPECT_EQ(Real("- -4"), 4.0);
  EXPECT_EQ(Real("-(1 + 2)"), -3.0);
  EXPECT_EQ(Real("((((1))))+1"), 2.0);
  EXPECT_EQ(Real("1-1"), 0.0);  // no space: still binary minus
}

TEST_F(ScriptGrammar, StringsJoin) {
  EXPECT_EQ(Text("'a' + 'b'"), "ab");
  EXPECT_EQ(Text("'bot_' .. 7"), "bot_7");
  EXPECT_EQ(Text("'d=' .. 3.5"), "d=3.500000");
  EXPECT_EQ(Text("1 .. 'x'"), "1x");
  EXPECT_EQ(Text("'a' .. 'b' .. 'c'"), "abc");
  // '..' shares a level with '+' and '-' (BT.CPP 4.10), left to right.
  EXPECT_EQ(Text("'n=' .. (1 + 2)"), "n=3.000000");
  EXPECT_EQ(Text("1 + 2 .. 'x'"), "3.000000x");
  EXPECT_THROW(Run("'n=' .. 1 + 2"), RuntimeError);  // ('n=' .. 1) + 2 adds text and a number
  EXPECT_EQ(Text("'flag ' .. true"), "flag true");
  EXPECT_EQ(Text("1 .. 2"), "12");
}

TEST_F(ScriptGrammar, ComparisonsGiveDoubleOneOrZero) {
  EXPECT_EQ(Real("1 < 2"), 1.0);
  EXPECT_EQ(Real("2 < 1"), 0.0);
  EXPECT_EQ(Real("2 <= 2"), 1.0);
  EXPECT_EQ(Real("3 <= 2"), 0.0);
  EXPECT_EQ(Real("3 > 2"), 1.0);
  EXPECT_EQ(Real("2 > 2"), 0.0);
  EXPECT_EQ(Real("2 >= 2"), 1.0);
  EXPECT_EQ(Real("1 >= 2"), 0.0);
  EXPECT_EQ(Real("2 == 2.0"), 1.0);
  EXPECT_EQ(Real("2 != 2"), 0.0);
  EXPECT_EQ(Real("2 != 3"), 1.0);
  EXPECT_EQ(Real("true == 1"), 1.0);
  EXPECT_EQ(Real("'abc' == 'abc'"), 1.0);
  EXPECT_EQ(Real("'abc' < 'abd'"), 1.0);
  EXPECT_EQ(Real("'abc' != 'abc'"), 0.0);
}

TEST_F(ScriptGrammar, EqualityOfDoublesUsesFloatEpsilon) {
  EXPECT_EQ(Real("0.1 + 0.2 == 0.3"), 1.0);
  EXPECT_EQ(Real("1.0 == 1.00000001"), 1.0);  // within float epsilon, as BT.CPP
  EXPECT_EQ(Real("1.0 == 1.001"), 0.0);
  EXPECT_EQ(Real("1.0 != 1.00000001"), 0.0);
}

TEST_F(ScriptGrammar, ComparisonsChainLikeBtCpp) {
  EXPECT_EQ(Real("1 < 2 < 3"), 1.0);
  EXPECT_EQ(Real("1 < 3 < 2"), 0.0);  // (1 < 3) < 2 would be true in C
  EXPECT_EQ(Real("3 > 2 > 1"), 1.0);
  EXPECT_EQ(Real("1 == 1 == 1"), 1.0);
  EXPECT_EQ(Real("2 == 2 == 1"), 0.0);  // 2 == 2 and 2 == 1
}

TEST_F(ScriptGrammar, NumbersComparedWithStringsReadTheString) {
  EXPECT_EQ(Real("'3' == 3"), 1.0);
  EXPECT_EQ(Real("2.5 < '10'"), 1.0);
  EXPECT_EQ(Real("'true' == 1"), 1.0);
  EXPECT_EQ(Real("0 == 'false'"), 1.0);
}

TEST_F(ScriptGrammar, LogicalOperators) {
  EXPECT_EQ(Real("1 && 1"), 1.0);
  EXPECT_EQ(Real("1 && 0"), 0.0);
  EXPECT_EQ(Real("0 || 0"), 0.0);
  EXPECT_EQ(Real("0 || 2"), 1.0);
  EXPECT_EQ(Real("!0"), 1.0);
  EXPECT_EQ(Real("!3"), 0.0);
  EXPECT_EQ(Real("!!3"), 1.0);
  EXPECT_EQ(Real("true && false"), 0.0);
  // '&&' binds tighter than '||'.
  EXPECT_EQ(Real("1 || 1 && 0"), 1.0);
  EXPECT_EQ(Real("(1 || 1) && 0"), 0.0);
  // '!' binds tighter than comparisons: !(1) == 0 is 0 == 0.
  EXPECT_EQ(Real("!1 == 0"), 1.0);
}

TEST_F(ScriptGrammar, LogicalOperatorsEvaluateBothSides) {
  // BT.CPP's '&&' and '||' do not short-circuit, so the right side's assignment happens.
  board_->Set("hits", std::int64_t{0});
  Run("0 && (hits := hits + 1)");
  Run("1 || (hits := hits + 1)");
  EXPECT_EQ(board_->Get<std::int64_t>("hits"), 2);
}

TEST_F(ScriptGrammar, BitwiseOperatorsOnIntegers) {
  EXPECT_EQ(Real("6 & 3"), 2.0);
  EXPECT_EQ(Real("6 | 3"), 7.0);
  EXPECT_EQ(Real("6 ^ 3"), 5.0);
  EXPECT_EQ(Real("~0"), -1.0);
  EXPECT_EQ(Real("~5"), -6.0);
  EXPECT_EQ(Real("0xF0 | 0x0F"), 255.0);
  EXPECT_EQ(Real("4.0 & 5"), 4.0);  // integral doubles are integers
  // BT.CPP 4.10: '&' binds tighter than '|' and '^', which share a level (left to right),
  // and all of them bind tighter than comparisons.
  EXPECT_EQ(Real("1 | 2 ^ 3 & 1"), 2.0);  // (1 | 2) ^ (3 & 1)
  EXPECT_EQ(Real("6 ^ 3 | 8"), 13.0);     // (6 ^ 3) | 8
  EXPECT_EQ(Real("1 | 1 == 2"), 0.0);     // (1 | 1) == 2
  EXPECT_EQ(Real("6 & 3 == 2"), 1.0);     // (6 & 3) == 2
  EXPECT_EQ(Real("1 + 2 & 3"), 3.0);      // (1 + 2) & 3
}

TEST_F(ScriptGrammar, Ternary) {
  EXPECT_EQ(Integer("1 ? 10 : 20"), 10);
  EXPECT_EQ(Integer("0 ? 10 : 20"), 20);
  EXPECT_EQ(Text("2 > 1 ? 'yes' : 'no'"), "yes");
  EXPECT_EQ(Integer("'text' ? 1 : 2"), 1);  // a non-empty string is true, as BT.CPP
  EXPECT_EQ(Integer("'' ? 1 : 2"), 2);
  // Right-associative: a ? b : (c ? d : e).
  EXPECT_EQ(Integer("0 ? 1 : 0 ? 2 : 3"), 3);
  EXPECT_EQ(Integer("0 ? 1 : 1 ? 2 : 3"), 2);
  // Looser than '||'.
  EXPECT_EQ(Integer("0 || 1 ? 5 : 6"), 5);
}

TEST_F(ScriptGrammar, TernaryEvaluatesOnlyTheChosenBranch) {
  Run("x := 0; 1 ? (x := 1) : (x := 2)");
  EXPECT_EQ(board_->Get<std::int64_t>("x"), 1);
  // As in BT.CPP, the middle branch is a full expression, an assignment included.
  Run("0 ? x := 5 : 7; 1 ? x := 6 : 7");
  EXPECT_EQ(board_->Get<std::int64_t>("x"), 6);
}

TEST_F(ScriptGrammar, AssignmentIsLowestAndRightAssociative) {
  Run("a := b := 3");
  EXPECT_EQ(board_->Get<std::int64_t>("a"), 3);
  EXPECT_EQ(board_->Get<std::int64_t>("b"), 3);
  Run("c := 1 < 2 ? 10 : 20");
  EXPECT_EQ(board_->Get<std::int64_t>("c"), 10);
  // An assignment's value is what the entry holds after it.
  EXPECT_EQ(Integer("i := 4"), 4);
  EXPECT_EQ(Integer("i += 1"), 5);
}

TEST_F(ScriptGrammar, CompoundAssignments) {
  Run("x := 10; x += 5");
  EXPECT_EQ(board_->Get<std::int64_t>("x"), 15);
  Run("x -= 3");
  EXPECT_EQ(board_->Get<std::int64_t>("x"), 12);
  Run("x *= 2");
  EXPECT_EQ(board_->Get<std::int64_t>("x"), 24);
  Run("x /= 8");
  EXPECT_EQ(board_->Get<std::int64_t>("x"), 3);
  Run("x = 7");
  EXPECT_EQ(board_->Get<std::int64_t>("x"), 7);
  Run("s := 'ab'; s += 'cd'");
  EXPECT_EQ(board_->Get<std::string>("s"), "abcd");
}

TEST_F(ScriptGrammar, NamesAndWhitespace) {
  board_->Set("_under_score9", std::int64_t{2});
  EXPECT_EQ(Real("_under_score9*2"), 4.0);
  EXPECT_EQ(Real("\t_under_score9\n*\r\n2 "), 4.0);
  // Keywords are whole words only.
  board_->Set("trueish", std::int64_t{5});
  EXPECT_EQ(Integer("trueish"), 5);
}

TEST_F(ScriptGrammar, CopiesShareTheProgramAndTheEntries) {
  Script original = Script::Compile("n := 1; n += 1", *board_, enums_);
  const Script copy = original;
  Script moved = std::move(original);
  copy.Execute();
  EXPECT_EQ(board_->Get<std::int64_t>("n"), 2);
  moved.Execute();
  EXPECT_EQ(board_->Get<std::int64_t>("n"), 2);
  EXPECT_EQ(moved.code(), "n := 1; n += 1");
}

}  // namespace
}  // namespace talon::bt
