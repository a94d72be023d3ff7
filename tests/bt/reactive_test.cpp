// ReactiveSequence and ReactiveFallback: every child re-ticked from the first, the running
// child halted when an earlier one decides, completed siblings reset (not halted).
#include <gtest/gtest.h>

#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

class ReactiveSequenceTest : public TreeTest {};

TEST_F(ReactiveSequenceTest, RechecksTheConditionEveryTickWhileTheActionRuns) {
  // Given a condition before an action that runs for two ticks,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="c" script="SUCCESS"/>
      <TestAction name="a" script="RUNNING,RUNNING,SUCCESS"/>
    </ReactiveSequence>)");
  // when ticked, then the condition is ticked and reset on every tick (tree 05):
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, c I->S, a I->R, c S->I
  // 2    | RUNNING | c I->S, c S->I
  // 3    | SUCCESS | c I->S, a R->S, c S->I, a S->I, rs R->S, rs S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "a I->R", "c S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"c I->S", "c S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"c I->S", "a R->S", "c S->I", "a S->I", "rs R->S", "rs S->I"}));
}

TEST_F(ReactiveSequenceTest, HaltsRunningChildWhenEarlierChildFails) {
  // Given a condition that fails on the second tick before a running action,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="c" script="SUCCESS,FAILURE,SUCCESS"/>
      <TestAction name="a" script="RUNNING,SUCCESS"/>
    </ReactiveSequence>)");
  // when ticked, then the failure halts the action, which rewinds its list:
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, c I->S, a I->R, c S->I
  // 2    | FAILURE | c I->F, c F->I, a R->I, rs R->F, rs F->I
  // 3    | RUNNING | rs I->R, c I->S, a I->R, c S->I       (a back at RUNNING, not SUCCESS)
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "a I->R", "c S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"c I->F", "c F->I", "a R->I", "rs R->F", "rs F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "a I->R", "c S->I"}));
}

TEST_F(ReactiveSequenceTest, CompletedSiblingIsResetNotHalted) {
  // Given two actions, the second running, the first finishing at once each tick,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestAction name="a1" script="SUCCESS,SUCCESS,FAILURE"/>
      <TestAction name="a2" script="RUNNING"/>
    </ReactiveSequence>)");
  // when ticked, then a1 is reset to IDLE each tick without rewinding (tree 07), so it
  // reaches its third entry and fails, which halts a2:
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, a1 I->S, a2 I->R, a1 S->I
  // 2    | RUNNING | a1 I->S, a1 S->I
  // 3    | FAILURE | a1 I->F, a1 F->I, a2 R->I, rs R->F, rs F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "a1 I->S", "a2 I->R", "a1 S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"a1 I->S", "a1 S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"a1 I->F", "a1 F->I", "a2 R->I", "rs R->F", "rs F->I"}));
}

TEST_F(ReactiveSequenceTest, HaltedByItsParentHaltsItsRunningChild) {
  // Given a ReactiveSequence with a running child, under a ReactiveFallback whose first child
  // starts succeeding on tick 2,
  LoadMain(R"(<ReactiveFallback name="rf">
      <TestCondition name="done" script="FAILURE,SUCCESS"/>
      <ReactiveSequence name="rs">
        <AlwaysSuccess name="ok"/>
        <TestAction name="a" script="RUNNING"/>
      </ReactiveSequence>
    </ReactiveFallback>)");
  // when ticked, then the halt resets rs's children in index order, then rs:
  // tick | root    | changes
  // 1    | RUNNING | rf I->R, done I->F, rs I->R, ok I->S, a I->R, ok S->I, done F->I
  // 2    | SUCCESS | done I->S, done S->I, a R->I, rs R->I, rf R->S, rf S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(),
            (List{"rf I->R", "done I->F", "rs I->R", "ok I->S", "a I->R", "ok S->I", "done F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"done I->S", "done S->I", "a R->I", "rs R->I", "rf R->S", "rf S->I"}));
}

TEST_F(ReactiveSequenceTest, AllChildrenSkippedIsSkipped) {
  LoadMain(R"(<ReactiveSequence name="rs">
      <AlwaysFailure name="f1" _skipIf="true"/>
    </ReactiveSequence>)");
  // tick | root    | changes
  // 1    | SKIPPED | rs I->R
  EXPECT_EQ(Tick(), NodeStatus::kSkipped);
  EXPECT_EQ(Changes(), (List{"rs I->R"}));
}

TEST_F(ReactiveSequenceTest, DeclaresNoPorts) {
  EXPECT_TRUE(factory_.Find("ReactiveSequence")->ports.empty());
  EXPECT_EQ(factory_.Find("ReactiveSequence")->kind, NodeKind::kControl);
}

class ReactiveFallbackTest : public TreeTest {};

TEST_F(ReactiveFallbackTest, HigherPriorityChildThatStartsSucceedingPreemptsTheRunningOne) {
  // Given a condition that succeeds from tick 3 before a running action,
  LoadMain(R"(<ReactiveFallback name="rf">
      <TestCondition name="c" script="FAILURE,FAILURE,SUCCESS"/>
      <TestAction name="a" script="RUNNING"/>
    </ReactiveFallback>)");
  // when ticked, then the success halts the running action:
  // tick | root    | changes
  // 1    | RUNNING | rf I->R, c I->F, a I->R, c F->I
  // 2    | RUNNING | c I->F, c F->I
  // 3    | SUCCESS | c I->S, c S->I, a R->I, rf R->S, rf S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rf I->R", "c I->F", "a I->R", "c F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"c I->F", "c F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"c I->S", "c S->I", "a R->I", "rf R->S", "rf S->I"}));
}

TEST_F(ReactiveFallbackTest, FailsWhenEveryChildFails) {
  LoadMain(R"(<ReactiveFallback name="rf">
      <TestCondition name="c" script="FAILURE"/>
      <TestAction name="a" script="RUNNING,FAILURE"/>
    </ReactiveFallback>)");
  // tick | root    | changes
  // 1    | RUNNING | rf I->R, c I->F, a I->R, c F->I
  // 2    | FAILURE | c I->F, a R->F, c F->I, a F->I, rf R->F, rf F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rf I->R", "c I->F", "a I->R", "c F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"c I->F", "a R->F", "c F->I", "a F->I", "rf R->F", "rf F->I"}));
}

TEST_F(ReactiveFallbackTest, DeclaresNoPorts) {
  EXPECT_TRUE(factory_.Find("ReactiveFallback")->ports.empty());
}

TEST_F(ReactiveSequenceTest, EarlierChildThatStartsRunningHaltsTheLaterRunningOne) {
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestAction name="a1" script="SUCCESS,RUNNING"/>
      <TestAction name="a2" script="RUNNING"/>
    </ReactiveSequence>)");
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, a1 I->S, a2 I->R, a1 S->I
  // 2    | RUNNING | a1 I->R, a2 R->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "a1 I->S", "a2 I->R", "a1 S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"a1 I->R", "a2 R->I"}));
}

TEST_F(ReactiveFallbackTest, EarlierChildThatStartsRunningHaltsTheLaterRunningOne) {
  LoadMain(R"(<ReactiveFallback name="rf">
      <TestAction name="a1" script="FAILURE,RUNNING"/>
      <TestAction name="a2" script="RUNNING"/>
    </ReactiveFallback>)");
  // tick | root    | changes
  // 1    | RUNNING | rf I->R, a1 I->F, a2 I->R, a1 F->I
  // 2    | RUNNING | a1 I->R, a2 R->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rf I->R", "a1 I->F", "a2 I->R", "a1 F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"a1 I->R", "a2 R->I"}));
}

TEST_F(ReactiveFallbackTest, HaltedByItsParentHaltsItsRunningChild) {
  // Given a ReactiveFallback with a running child under a ReactiveSequence whose gate fails,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="gate" script="SUCCESS,FAILURE"/>
      <ReactiveFallback name="rf">
        <AlwaysFailure name="no"/>
        <TestAction name="a" script="RUNNING"/>
      </ReactiveFallback>
    </ReactiveSequence>)");
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, gate I->S, rf I->R, no I->F, a I->R, no F->I, gate S->I
  // 2    | FAILURE | gate I->F, gate F->I, a R->I, rf R->I, rs R->F, rs F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(),
            (List{"rs I->R", "gate I->S", "rf I->R", "no I->F", "a I->R", "no F->I", "gate S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"gate I->F", "gate F->I", "a R->I", "rf R->I", "rs R->F", "rs F->I"}));
}

}  // namespace
}  // namespace talon::bt
