// Switch2..Switch6: the matching case's child (text, number or enum), the default otherwise,
// the running child halted when the case changes.
#include <gtest/gtest.h>

#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

class SwitchTest : public TreeTest {};

TEST_F(SwitchTest, ChangeOfCaseHaltsTheRunningChild) {
  // Given a Switch2 on {mode} with two running cases and a default that succeeds,
  LoadMain(R"(<Switch2 name="sw" variable="{mode}" case_1="left" case_2="right">
      <TestAction name="l" script="RUNNING"/>
      <TestAction name="r" script="RUNNING"/>
      <TestAction name="d" script="SUCCESS"/>
    </Switch2>)");
  // when the mode changes between ticks, then the running case is halted; the Switch reports
  // its own status after its child's (it does not set RUNNING first):
  // tick | mode  | root    | changes
  // 1    | left  | RUNNING | l I->R, sw I->R
  // 2    | right | RUNNING | l R->I, r I->R
  // 3    | other | SUCCESS | r R->I, d I->S, d S->I, sw R->S, sw S->I
  Board().Set("mode", std::string("left"));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"l I->R", "sw I->R"}));
  Board().Set("mode", std::string("right"));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"l R->I", "r I->R"}));
  Board().Set("mode", std::string("other"));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"r R->I", "d I->S", "d S->I", "sw R->S", "sw S->I"}));
}

TEST_F(SwitchTest, ComparesNumbersAndEnumNames) {
  // Given a Switch3 on an integer entry, with cases written as a number, a real and an enum,
  factory_.RegisterScriptEnum("THREE", 3);
  LoadMain(R"(<Switch3 name="sw" variable="{n}" case_1="1" case_2="2.0" case_3="THREE">
      <AlwaysSuccess name="one"/>
      <AlwaysSuccess name="two"/>
      <AlwaysSuccess name="three"/>
      <AlwaysFailure name="other"/>
    </Switch3>)");
  // when n is 1, 2, 3 and 4, then the matching child runs:
  // n | changes
  // 1 | one I->S, one S->I, sw I->S, sw S->I
  // 2 | two ...; 3 | three ...; 4 | other I->F, other F->I, sw I->F, sw F->I
  const std::vector<std::string> expected = {"one", "two", "three", "other"};
  for (int n = 1; n <= 4; ++n) {
    Board().Set("n", n);
    Tick();
    const std::string& name = expected[n - 1];
    const char letter = n == 4 ? 'F' : 'S';
    EXPECT_EQ(Changes(),
              (List{name + " I->" + letter, name + " " + letter + "->I",
                    std::string("sw I->") + letter, std::string("sw ") + letter + "->I"}))
        << "n = " << n;
  }
}

TEST_F(SwitchTest, HaltedByParentHaltsTheRunningCase) {
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="gate" script="SUCCESS,FAILURE,SUCCESS"/>
      <Switch2 name="sw" variable="a" case_1="a" case_2="b">
        <TestAction name="ca" script="RUNNING,SUCCESS"/>
        <AlwaysFailure name="cb"/>
        <AlwaysFailure name="d"/>
      </Switch2>
    </ReactiveSequence>)");
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, gate I->S, ca I->R, sw I->R, gate S->I
  // 2    | FAILURE | gate I->F, gate F->I, ca R->I, sw R->I, rs R->F, rs F->I
  // 3    | RUNNING | rs I->R, gate I->S, ca I->R, sw I->R, gate S->I     (ca rewound)
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "gate I->S", "ca I->R", "sw I->R", "gate S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"gate I->F", "gate F->I", "ca R->I", "sw R->I", "rs R->F", "rs F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "gate I->S", "ca I->R", "sw I->R", "gate S->I"}));
}

TEST_F(SwitchTest, PortsAreVariableAndOneStringCasePerCase) {
  // Given Switch2 ... Switch6, then each has `variable` and case_1 ... case_N,
  for (int n = 2; n <= 6; ++n) {
    const std::string type = "Switch" + std::to_string(n);
    const NodeManifest* manifest = factory_.Find(type);
    ASSERT_NE(manifest, nullptr) << type;
    ASSERT_EQ(manifest->ports.size(), static_cast<std::size_t>(n + 1)) << type;
    EXPECT_EQ(manifest->ports[0].name, "variable");
    EXPECT_TRUE(manifest->ports[0].required()) << type;
    for (int i = 1; i <= n; ++i) {
      EXPECT_EQ(manifest->ports[i].name, "case_" + std::to_string(i)) << type;
      EXPECT_EQ(manifest->ports[i].type, &TypeOf<std::string>());
    }
    EXPECT_EQ(manifest->min_children, n + 1);
    EXPECT_EQ(manifest->max_children, n + 1);
  }
  // and a Switch2 with two children is a load error.
  const LoadError error = test::LoadErrorOf(
      factory_, test::MainTree(R"(<Switch2 name="sw" variable="x" case_1="a" case_2="b">
      <AlwaysSuccess/><AlwaysSuccess/>
    </Switch2>)"));
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("Switch2 takes exactly 3 children, has 2"),
            std::string::npos)
      << error.what();
}

TEST_F(SwitchTest, VariableNeverWrittenTakesTheDefault) {
  // BT.CPP: "no variable? jump to default" (getInput fails, match_index stays NUM_CASES).
  LoadMain(R"(<Switch2 name="sw" variable="{mode}" case_1="a" case_2="b">
      <AlwaysFailure name="ca"/>
      <AlwaysFailure name="cb"/>
      <AlwaysSuccess name="d"/>
    </Switch2>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_FALSE(tree_->last_error().has_value());
}

TEST_F(SwitchTest, CaseNeverWrittenIsNotAMatch) {
  LoadMain(R"(<Switch2 name="sw" variable="b" case_1="{c1}" case_2="b">
      <AlwaysFailure name="ca"/>
      <AlwaysSuccess name="cb"/>
      <AlwaysFailure name="d"/>
    </Switch2>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_FALSE(tree_->last_error().has_value());
}

TEST_F(SwitchTest, CaseNotWrittenNeverMatchesEvenAnEmptyVariable) {
  // Given a Switch2 with only case_1 written, and an empty string variable,
  LoadMain(R"(<Switch2 name="sw" variable="{v}" case_1="a">
      <AlwaysFailure name="ca"/>
      <AlwaysFailure name="cb"/>
      <AlwaysSuccess name="d"/>
    </Switch2>)");
  Board().Set("v", std::string());
  // when ticked, then the default runs: an unwritten case is no case (BT.CPP's getInput fails
  // for it), it is not the empty string.
  // tick | root    | changes
  // 1    | SUCCESS | d I->S, d S->I, sw I->S, sw S->I
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"d I->S", "d S->I", "sw I->S", "sw S->I"}));
}

TEST_F(SwitchTest, NumbersCompareByTheirLeadingIntegerLikeBehaviorTreeCpp) {
  // BT.CPP's CheckStringEquality reads "1.5" as the integer 1 (from_chars stops at '.'), so
  // cases 1.5 and 1.7 both match a variable 1.7: the first one wins. Kept on purpose.
  LoadMain(R"(<Switch2 name="sw" variable="1.7" case_1="1.5" case_2="1.7">
      <AlwaysSuccess name="first"/>
      <AlwaysFailure name="second"/>
      <AlwaysFailure name="d"/>
    </Switch2>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
}

}  // namespace
}  // namespace talon::bt
