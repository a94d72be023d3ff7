// The BT.CPP value rules of scripts: which type each result and each stored entry has.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "bt/core/errors.hpp"
#include "bt/script/script.hpp"

namespace talon::bt {
namespace {

class ScriptValues : public ::testing::Test {
 protected:
  Value Run(std::string_view code) { return Script::Compile(code, *board_, enums_).Execute(); }
  const Value& Stored(std::string_view key) { return board_->Resolve(key).value(); }

  std::shared_ptr<Blackboard> board_ = Blackboard::Create();
  ScriptEnums enums_;
};

TEST_F(ScriptValues, IntegerLiteralCreatesAnIntegerEntry) {
  Run("x := 0");
  ASSERT_NE(Stored("x").TryGet<std::int64_t>(), nullptr);
  EXPECT_EQ(*Stored("x").TryGet<std::int64_t>(), 0);
  Run("h := 0x10");
  ASSERT_NE(Stored("h").TryGet<std::int64_t>(), nullptr);
  EXPECT_EQ(*Stored("h").TryGet<std::int64_t>(), 16);
}

TEST_F(ScriptValues, NaturalTypesOfNewEntries) {
  Run("r := 2.5; s := 'text'; b := true; e := 1e2");
  ASSERT_NE(Stored("r").TryGet<double>(), nullptr);
  EXPECT_EQ(*Stored("r").TryGet<double>(), 2.5);
  ASSERT_NE(Stored("s").TryGet<std::string>(), nullptr);
  EXPECT_EQ(*Stored("s").TryGet<std::string>(), "text");
  ASSERT_NE(Stored("b").TryGet<bool>(), nullptr);
  EXPECT_TRUE(*Stored("b").TryGet<bool>());
  ASSERT_NE(Stored("e").TryGet<double>(), nullptr);
  EXPECT_EQ(*Stored("e").TryGet<double>(), 100.0);
}

TEST_F(ScriptValues, ArithmeticGivesDoubles) {
  // Conformance README item 10: `c := a * b - 3` with a=2, b=7 gives 11.0.
  Run("a := 2; b := 7; c := a * b - 3; d := b / a; e := a + b; f := -a");
  for (const char* key : {"c", "d", "e", "f"}) {
    EXPECT_NE(Stored(key).TryGet<double>(), nullptr) << key << " should be a double";
  }
  EXPECT_EQ(*Stored("c").TryGet<double>(), 11.0);
  EXPECT_EQ(*Stored("d").TryGet<double>(), 3.5);
  EXPECT_EQ(*Stored("e").TryGet<double>(), 9.0);
  EXPECT_EQ(*Stored("f").TryGet<double>(), -2.0);
  // Unary minus is arithmetic too: `-3` is a double, as BT.CPP's prefix operator makes it.
  Run("m := -3");
  ASSERT_NE(Stored("m").TryGet<double>(), nullptr);
  EXPECT_EQ(*Stored("m").TryGet<double>(), -3.0);
}

TEST_F(ScriptValues, CopyingAnIntegerKeepsItAnInteger) {
  Run("a := 5; b := a");
  ASSERT_NE(Stored("b").TryGet<std::int64_t>(), nullptr);
  EXPECT_EQ(*Stored("b").TryGet<std::int64_t>(), 5);
  Run("c := 1 ? a : 2.5");
  EXPECT_NE(Stored("c").TryGet<std::int64_t>(), nullptr);
}

TEST_F(ScriptValues, AnIntegerEntryStaysAnIntegerAfterIntegralUpdates) {
  Run("i := 10; i /= 2; i += 3");
  ASSERT_NE(Stored("i").TryGet<std::int64_t>(), nullptr);
  EXPECT_EQ(*Stored("i").TryGet<std::int64_t>(), 8);
  Run("i := i * 1.5");  // 12.0 is integral
  ASSERT_NE(Stored("i").TryGet<std::int64_t>(), nullptr);
  EXPECT_EQ(*Stored("i").TryGet<std::int64_t>(), 12);
  Run("count := 0; count += 1; count += 1");
  ASSERT_NE(Stored("count").TryGet<std::int64_t>(), nullptr);
  EXPECT_EQ(*Stored("count").TryGet<std::int64_t>(), 2);
}

TEST_F(ScriptValues, IntegersStayExactBeyondTheDoubleMantissa) {
  // 2^53 + 1 does not survive a trip through double; integer to integer copies must not take it.
  Run("big := 0; big = 9007199254740993; copy := 1; copy = big");
  ASSERT_NE(Stored("copy").TryGet<std::int64_t>(), nullptr);
  EXPECT_EQ(*Stored("copy").TryGet<std::int64_t>(), 9007199254740993);
  board_->Set("huge", std::uint64_t{18446744073709551615u});
  ASSERT_NE(Run("huge").TryGet<double>(), nullptr);  // beyond int64: read as a number, not wrapped
  EXPECT_EQ(*Run("huge").TryGet<double>(), 18446744073709551616.0);
}

TEST_F(ScriptValues, ADoubleEntryTakesIntegersAsDoubles) {
  Run("r := 1.5; r := 4");
  ASSERT_NE(Stored("r").TryGet<double>(), nullptr);
  EXPECT_EQ(*Stored("r").TryGet<double>(), 4.0);
}

TEST_F(ScriptValues, AFractionIntoAnIntegerEntryIsAnError) {
  Run("w := 10");
  try {
    Run("w /= 4");
    FAIL() << "expected a RuntimeError";
  } catch (const RuntimeError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("Invalid floating point to integer conversion"), std::string::npos)
        << message;
    EXPECT_NE(message.find("'w'"), std::string::npos) << message;
    EXPECT_NE(message.find("2.5"), std::string::npos) << message;
  }
  // The entry keeps its old value.
  EXPECT_EQ(*Stored("w").TryGet<std::int64_t>(), 10);
}

TEST_F(ScriptValues, ComparisonAndLogicResultsAreDoubles) {
  Run("n := 3; allow := n <= 2; big := n > 2; both := 1 && 1; either := 0 || 0; no := !n");
  for (const char* key : {"allow", "big", "both", "either", "no"}) {
    EXPECT_NE(Stored(key).TryGet<double>(), nullptr) << key << " should be a double";
  }
  EXPECT_EQ(*Stored("allow").TryGet<double>(), 0.0);
  EXPECT_EQ(*Stored("big").TryGet<double>(), 1.0);
  EXPECT_EQ(*Stored("both").TryGet<double>(), 1.0);
  EXPECT_EQ(*Stored("either").TryGet<double>(), 0.0);
  EXPECT_EQ(*Stored("no").TryGet<double>(), 0.0);
  Run("mask := 6 & 3; inv := ~1");
  ASSERT_NE(Stored("mask").TryGet<double>(), nullptr);
  EXPECT_EQ(*Stored("mask").TryGet<double>(), 2.0);
  ASSERT_NE(Stored("inv").TryGet<double>(), nullptr);
  EXPECT_EQ(*Stored("inv").TryGet<double>(), -2.0);
}

TEST_F(ScriptValues, ConcatenationFormatsNumbersLikeBtCpp) {
  Run("id := 7; name := 'bot_' .. id; d := 'd=' .. 3.5; neg := '' .. (0 - 2)");
  EXPECT_EQ(*Stored("name").TryGet<std::string>(), "bot_7");
  EXPECT_EQ(*Stored("d").TryGet<std::string>(), "d=3.500000");
  EXPECT_EQ(*Stored("neg").TryGet<std::string>(), "-2.000000");
}

TEST_F(ScriptValues, AssigningToAStringEntry) {
  Run("s := 'a'; s := 'b'; s = 'c'");
  EXPECT_EQ(*Stored("s").TryGet<std::string>(), "c");
  EXPECT_THROW(Run("s := 3"), RuntimeError);  // BT.CPP refuses a number into a string
}

TEST_F(ScriptValues, AStringIntoANumericEntryIsParsed) {
  Run("n := 1; n := '42'");
  ASSERT_NE(Stored("n").TryGet<std::int64_t>(), nullptr);
  EXPECT_EQ(*Stored("n").TryGet<std::int64_t>(), 42);
  EXPECT_THROW(Run("n := 'forty'"), RuntimeError);
}

TEST_F(ScriptValues, EntriesOfPortTypesKeepTheirType) {
  board_->Set("small", 3);  // int, as an int port writes it
  board_->Set("flag", false);
  board_->Set("ratio", 0.5f);
  Run("small += 2; flag := 1; ratio *= 3");
  ASSERT_NE(Stored("small").TryGet<int>(), nullptr);
  EXPECT_EQ(*Stored("small").TryGet<int>(), 5);
  ASSERT_NE(Stored("flag").TryGet<bool>(), nullptr);
  EXPECT_TRUE(*Stored("flag").TryGet<bool>());
  ASSERT_NE(Stored("ratio").TryGet<float>(), nullptr);
  EXPECT_FLOAT_EQ(*Stored("ratio").TryGet<float>(), 1.5f);
  EXPECT_EQ(Run("small * 2").TryGet<double>() != nullptr, true);
}

TEST_F(ScriptValues, AnEmptyEntryWithADeclaredTypeTakesThatType) {
  board_->Resolve("speed").Declare(TypeOf<int>());
  board_->Resolve("gain").Declare(TypeOf<double>());
  board_->Resolve("label").Declare(TypeOf<std::string>());
  board_->Resolve("armed").Declare(TypeOf<bool>());
  board_->Resolve("offsets").Declare(TypeOf<std::vector<double>>());
  Run("speed := 2 * 3; gain := 2; label := 5; armed := 'true'; offsets := '1;2.5'");
  ASSERT_NE(Stored("speed").TryGet<int>(), nullptr);
  EXPECT_EQ(*Stored("speed").TryGet<int>(), 6);
  ASSERT_NE(Stored("gain").TryGet<double>(), nullptr);
  EXPECT_EQ(*Stored("gain").TryGet<double>(), 2.0);
  ASSERT_NE(Stored("label").TryGet<std::string>(), nullptr);
  EXPECT_EQ(*Stored("label").TryGet<std::string>(), "5");
  ASSERT_NE(Stored("armed").TryGet<bool>(), nullptr);
  EXPECT_TRUE(*Stored("armed").TryGet<bool>());
  ASSERT_NE(Stored("offsets").TryGet<std::vector<double>>(), nullptr);
  EXPECT_EQ(*Stored("offsets").TryGet<std::vector<double>>(), (std::vector<double>{1.0, 2.5}));
}

TEST_F(ScriptValues, ADeclaredIntegerEntryRefusesAFraction) {
  board_->Resolve("speed").Declare(TypeOf<int>());
  try {
    Run("speed := 2.5");
    FAIL() << "expected a RuntimeError";
  } catch (const RuntimeError& error) {
    EXPECT_NE(std::string(error.what()).find("Invalid floating point to integer conversion"),
              std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(board_->Resolve("speed").has_value());
}

TEST_F(ScriptValues, PlainAssignWorksOnADeclaredButUnwrittenEntry) {
  // A typed port created the entry, as in BT.CPP, so '=' may write it.
  board_->Resolve("speed").Declare(TypeOf<int>());
  Run("speed = 4");
  ASSERT_NE(Stored("speed").TryGet<int>(), nullptr);
  EXPECT_EQ(*Stored("speed").TryGet<int>(), 4);
}

TEST_F(ScriptValues, EnumsAreDoubleConstantsAndShadowBlackboardNames) {
  enums_ = {{"RED", 0}, {"GREEN", 1}, {"BLUE", 2}};
  board_->Set("BLUE", std::string("a blackboard entry"));
  Run("colour := BLUE; is_green := colour == GREEN");
  ASSERT_NE(Stored("colour").TryGet<double>(), nullptr);
  EXPECT_EQ(*Stored("colour").TryGet<double>(), 2.0);
  EXPECT_EQ(*Stored("is_green").TryGet<double>(), 0.0);
  // A string holding an enum name compares with a number as that enum's value.
  EXPECT_EQ(*Run("'GREEN' == 1").TryGet<double>(), 1.0);
  // Enums are fixed when compiling; changing the map afterwards changes nothing.
  const Script script = Script::Compile("RED + 1", *board_, enums_);
  enums_["RED"] = 40;
  EXPECT_EQ(*script.Execute().TryGet<double>(), 1.0);
}

TEST_F(ScriptValues, ExecuteAsConditionReadsNumbersAndBools) {
  board_->Set("n", std::int64_t{3});
  EXPECT_TRUE(Script::Compile("n == 3", *board_, enums_).ExecuteAsCondition());
  EXPECT_FALSE(Script::Compile("n > 3", *board_, enums_).ExecuteAsCondition());
  EXPECT_TRUE(Script::Compile("n", *board_, enums_).ExecuteAsCondition());
  EXPECT_FALSE(Script::Compile("n - 3", *board_, enums_).ExecuteAsCondition());
  EXPECT_TRUE(Script::Compile("0.5", *board_, enums_).ExecuteAsCondition());
  EXPECT_TRUE(Script::Compile("true", *board_, enums_).ExecuteAsCondition());
  EXPECT_FALSE(Script::Compile("false", *board_, enums_).ExecuteAsCondition());
  EXPECT_FALSE(Script::Compile("n := 0", *board_, enums_).ExecuteAsCondition());
}

}  // namespace
}  // namespace talon::bt
