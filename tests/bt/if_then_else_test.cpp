// IfThenElse (condition ticked once per run) and WhileDoElse (condition re-checked each tick).
#include <gtest/gtest.h>

#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

class IfThenElseTest : public TreeTest {};

TEST_F(IfThenElseTest, TicksTheConditionOncePerRunAndRunsTheChosenBranch) {
  // Given a condition that succeeds, then fails, a "then" that runs a tick, and an "else",
  LoadMain(R"(<IfThenElse name="ite">
      <TestCondition name="c" script="SUCCESS,FAILURE"/>
      <TestAction name="then" script="RUNNING,SUCCESS"/>
      <TestAction name="else" script="FAILURE"/>
    </IfThenElse>)");
  // when ticked, then c is not ticked while "then" runs (its list does not advance), and the
  // second run takes the else branch:
  // tick | root    | changes
  // 1    | RUNNING | ite I->R, c I->S, then I->R
  // 2    | SUCCESS | then R->S, c S->I, then S->I, ite R->S, ite S->I
  // 3    | FAILURE | ite I->R, c I->F, else I->F, c F->I, else F->I, ite R->F, ite F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"ite I->R", "c I->S", "then I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"then R->S", "c S->I", "then S->I", "ite R->S", "ite S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"ite I->R", "c I->F", "else I->F", "c F->I", "else F->I", "ite R->F",
                             "ite F->I"}));
}

TEST_F(IfThenElseTest, WithoutElseAFailedConditionFailsAndIsNotReset) {
  // Given two children and a condition that fails, then succeeds,
  LoadMain(R"(<IfThenElse name="ite">
      <TestCondition name="c" script="FAILURE,SUCCESS"/>
      <AlwaysSuccess name="then"/>
    </IfThenElse>)");
  // when ticked, then the first run fails leaving c FAILURE, so the next reports F->S (tree 20):
  // tick | root    | changes
  // 1    | FAILURE | ite I->R, c I->F, ite R->F, ite F->I
  // 2    | SUCCESS | ite I->R, c F->S, then I->S, c S->I, then S->I, ite R->S, ite S->I
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"ite I->R", "c I->F", "ite R->F", "ite F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"ite I->R", "c F->S", "then I->S", "c S->I", "then S->I", "ite R->S",
                             "ite S->I"}));
}

TEST_F(IfThenElseTest, HaltResetsTheBranchAndTheNextRunChecksTheConditionAgain) {
  // Given an IfThenElse running its "then" branch, halted by its reactive parent,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="gate" script="SUCCESS,FAILURE,SUCCESS"/>
      <IfThenElse name="ite">
        <TestCondition name="c" script="SUCCESS,FAILURE"/>
        <TestAction name="then" script="RUNNING,SUCCESS"/>
        <TestAction name="else" script="RUNNING"/>
      </IfThenElse>
    </ReactiveSequence>)");
  // when ticked, then "then" is halted and the next run evaluates c again (else branch):
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, gate I->S, ite I->R, c I->S, then I->R, gate S->I
  // 2    | FAILURE | gate I->F, gate F->I, c S->I, then R->I, ite R->I, rs R->F, rs F->I
  // 3    | RUNNING | rs I->R, gate I->S, ite I->R, c I->F, else I->R, gate S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(),
            (List{"rs I->R", "gate I->S", "ite I->R", "c I->S", "then I->R", "gate S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"gate I->F", "gate F->I", "c S->I", "then R->I", "ite R->I", "rs R->F",
                             "rs F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(),
            (List{"rs I->R", "gate I->S", "ite I->R", "c I->F", "else I->R", "gate S->I"}));
}

TEST_F(IfThenElseTest, TakesTwoOrThreeChildrenAndNoPorts) {
  EXPECT_TRUE(factory_.Find("IfThenElse")->ports.empty());
  const LoadError error = test::LoadErrorOf(
      factory_, test::MainTree(R"(<IfThenElse name="ite"><AlwaysSuccess/></IfThenElse>)"));
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("IfThenElse takes 2 to 3 children, has 1"),
            std::string::npos)
      << error.what();
}

class WhileDoElseTest : public TreeTest {};

TEST_F(WhileDoElseTest, ConditionChangeHaltsTheRunningBranch) {
  // Given a condition that holds for two ticks, and "do" and "else" branches that run,
  LoadMain(R"(<WhileDoElse name="wde">
      <TestCondition name="c" script="SUCCESS,SUCCESS,FAILURE"/>
      <TestAction name="do" script="RUNNING"/>
      <TestAction name="else" script="RUNNING"/>
    </WhileDoElse>)");
  // when ticked, then c is re-ticked every tick without reset, and its change halts "do":
  // tick | root    | changes
  // 1    | RUNNING | wde I->R, c I->S, do I->R
  // 2    | RUNNING | (none: c stays SUCCESS, do stays RUNNING)
  // 3    | RUNNING | c S->F, do R->I, else I->R
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"wde I->R", "c I->S", "do I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), List{});
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"c S->F", "do R->I", "else I->R"}));
}

TEST_F(WhileDoElseTest, WithoutElseAFalseConditionHaltsTheBodyAndFails) {
  // Given two children (tree 23),
  LoadMain(R"(<WhileDoElse name="wde">
      <TestCondition name="c" script="SUCCESS,FAILURE"/>
      <TestAction name="do" script="RUNNING"/>
    </WhileDoElse>)");
  // tick | root    | changes
  // 1    | RUNNING | wde I->R, c I->S, do I->R
  // 2    | FAILURE | c S->F, c F->I, do R->I, wde R->F, wde F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"wde I->R", "c I->S", "do I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"c S->F", "c F->I", "do R->I", "wde R->F", "wde F->I"}));
}

TEST_F(WhileDoElseTest, HaltedByParentHaltsTheRunningBranch) {
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="gate" script="SUCCESS,FAILURE"/>
      <WhileDoElse name="wde">
        <TestCondition name="c" script="SUCCESS"/>
        <TestAction name="do" script="RUNNING"/>
      </WhileDoElse>
    </ReactiveSequence>)");
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, gate I->S, wde I->R, c I->S, do I->R, gate S->I
  // 2    | FAILURE | gate I->F, gate F->I, c S->I, do R->I, wde R->I, rs R->F, rs F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(),
            (List{"rs I->R", "gate I->S", "wde I->R", "c I->S", "do I->R", "gate S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"gate I->F", "gate F->I", "c S->I", "do R->I", "wde R->I", "rs R->F",
                             "rs F->I"}));
}

TEST_F(WhileDoElseTest, TakesTwoOrThreeChildrenAndNoPorts) {
  EXPECT_TRUE(factory_.Find("WhileDoElse")->ports.empty());
  EXPECT_EQ(factory_.Find("WhileDoElse")->min_children, 2);
  EXPECT_EQ(factory_.Find("WhileDoElse")->max_children, 3);
}

TEST_F(IfThenElseTest, RunningConditionIsTickedAgainUntilItDecides) {
  LoadMain(R"(<IfThenElse name="ite">
      <TestAction name="c" script="RUNNING,SUCCESS"/>
      <AlwaysSuccess name="then"/>
      <AlwaysFailure name="else"/>
    </IfThenElse>)");
  // tick | root    | changes
  // 1    | RUNNING | ite I->R, c I->R
  // 2    | SUCCESS | c R->S, then I->S, c S->I, then S->I, ite R->S, ite S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"ite I->R", "c I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(),
            (List{"c R->S", "then I->S", "c S->I", "then S->I", "ite R->S", "ite S->I"}));
}

TEST_F(WhileDoElseTest, EachChangeOfTheConditionHaltsTheOtherBranch) {
  LoadMain(R"(<WhileDoElse name="w">
      <TestCondition name="c" script="SUCCESS,FAILURE,SUCCESS"/>
      <TestAction name="do" script="RUNNING"/>
      <TestAction name="else" script="RUNNING"/>
    </WhileDoElse>)");
  // tick | root    | changes
  // 1    | RUNNING | w I->R, c I->S, do I->R
  // 2    | RUNNING | c S->F, do R->I, else I->R
  // 3    | RUNNING | c F->S, else R->I, do I->R
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"w I->R", "c I->S", "do I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"c S->F", "do R->I", "else I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"c F->S", "else R->I", "do I->R"}));
}

}  // namespace
}  // namespace talon::bt
