// Pre-conditions (_failureIf, _successIf, _skipIf, _while) and post-conditions (_onSuccess,
// _onFailure, _post, _onHalted), as BehaviorTree.CPP evaluates them.
#include <gtest/gtest.h>

#include <cstdint>

#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

class PrePostConditionsTest : public TreeTest {};

TEST_F(PrePostConditionsTest, SkipIfSkipsWithoutTickingSoTheScriptDoesNotAdvance) {
  // Given a leaf skipped while `skip` holds, before a leaf that succeeds,
  LoadMain(R"(<Sequence name="seq">
      <TestAction name="a" script="FAILURE,SUCCESS" _skipIf="skip"/>
      <AlwaysSuccess name="s"/>
    </Sequence>)");
  // when ticked with skip true, then false, then a's first entry is still FAILURE (tree 42):
  // skip  | root    | changes
  // true  | SUCCESS | seq I->R, s I->S, s S->I, seq R->S, seq S->I
  // false | FAILURE | seq I->R, a I->F, a F->I, seq R->F, seq F->I
  Board().Set("skip", true);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"seq I->R", "s I->S", "s S->I", "seq R->S", "seq S->I"}));
  Board().Set("skip", false);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"seq I->R", "a I->F", "a F->I", "seq R->F", "seq F->I"}));
}

TEST_F(PrePostConditionsTest, SuccessIfAndFailureIfDecideWithoutTicking) {
  // Given a failing leaf with _successIf and a succeeding leaf with _failureIf, both true,
  LoadMain(R"(<Sequence name="seq">
      <TestAction name="f" script="FAILURE" _successIf="true"/>
      <TestAction name="s" script="SUCCESS,RUNNING" _failureIf="1 == 1"/>
    </Sequence>)");
  // when ticked, then their statuses are forced and their lists do not advance:
  // tick | root    | changes
  // 1    | FAILURE | seq I->R, f I->S, s I->F, f S->I, s F->I, seq R->F, seq F->I
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"seq I->R", "f I->S", "s I->F", "f S->I", "s F->I", "seq R->F", "seq F->I"}));
}

TEST_F(PrePostConditionsTest, FailureIfIsCheckedBeforeSuccessIfAndSkipIf) {
  LoadMain(R"(<AlwaysSuccess name="s" _skipIf="true" _successIf="true" _failureIf="true"/>)");
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
}

TEST_F(PrePostConditionsTest, PreConditionsAreCheckedOnlyWhenTheNodeStarts) {
  // Given a running action whose _failureIf becomes true while it runs,
  LoadMain(R"(<TestAction name="a" script="RUNNING,RUNNING,SUCCESS" _failureIf="stop"/>)");
  // when ticked, then the action runs to its end: BT.CPP checks these only from IDLE
  // (BT.CPP issue #533; only _while is re-checked while RUNNING). BT.CPP PR #1101 proposes
  // re-checking _successIf/_failureIf while RUNNING; this follows checkPreConditions without it.
  // stop  | root
  // false | RUNNING
  // true  | RUNNING
  // true  | SUCCESS
  // true  | FAILURE   (a new run: checked again)
  Board().Set("stop", false);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  Board().Set("stop", true);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
}

TEST_F(PrePostConditionsTest, WhileFalseWhileRunningHaltsTheNodeAndSkipsIt) {
  // Given a Sequence with _while over a running action (tree 43),
  LoadMain(R"(<Fallback name="fb">
      <Sequence name="seq" _while="go">
        <TestAction name="a" script="RUNNING"/>
      </Sequence>
      <AlwaysFailure name="f"/>
    </Fallback>)");
  // when `go` turns false while seq runs, then seq is halted (a rewound) and skipped, so the
  // Fallback moves on to f; while IDLE a false _while skips at once:
  // go    | root    | changes
  // true  | RUNNING | fb I->R, seq I->R, a I->R
  // false | FAILURE | a R->I, seq R->I, f I->F, f F->I, fb R->F, fb F->I
  // false | FAILURE | fb I->R, f I->F, f F->I, fb R->F, fb F->I
  Board().Set("go", true);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"fb I->R", "seq I->R", "a I->R"}));
  Board().Set("go", false);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"a R->I", "seq R->I", "f I->F", "f F->I", "fb R->F", "fb F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"fb I->R", "f I->F", "f F->I", "fb R->F", "fb F->I"}));
}

TEST_F(PrePostConditionsTest, WhileOnALeafHaltsAndRewindsIt) {
  // Given _while on a TestAction (tree 44),
  LoadMain(R"(<TestAction name="a" script="RUNNING,RUNNING,SUCCESS" _while="go"/>)");
  // go    | root    | changes
  // true  | RUNNING | a I->R
  // false | SKIPPED | a R->I
  // true  | RUNNING | a I->R       (rewound by the halt: entry 1, not entry 2)
  // true  | RUNNING |
  // true  | SUCCESS | a R->S, a S->I
  Board().Set("go", true);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"a I->R"}));
  Board().Set("go", false);
  EXPECT_EQ(Tick(), NodeStatus::kSkipped);
  EXPECT_EQ(Changes(), (List{"a R->I"}));
  Board().Set("go", true);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"a I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
}

TEST_F(PrePostConditionsTest, PostConditionsRunOnTheMatchingResult) {
  // Given a leaf that fails, then succeeds, with all three completion scripts,
  LoadMain(R"(<Sequence name="seq">
      <Script name="init" code="ok := 0; ko := 0; post := 0" _skipIf="post != 0"/>
      <TestAction name="a" script="FAILURE,RUNNING,SUCCESS"
                  _onSuccess="ok += 1" _onFailure="ko += 1" _post="post += 1"/>
    </Sequence>)");
  // tick | a       | ok | ko | post
  // 1    | FAILURE | 0  | 1  | 1
  // 2    | RUNNING | 0  | 1  | 1       (no post-condition while RUNNING)
  // 3    | SUCCESS | 1  | 1  | 2
  Board().Set("post", 0);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Board().Get<std::int64_t>("ok"), 0);
  EXPECT_EQ(Board().Get<std::int64_t>("ko"), 1);
  EXPECT_EQ(Board().Get<std::int64_t>("post"), 1);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Board().Get<std::int64_t>("post"), 1);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Board().Get<std::int64_t>("ok"), 1);
  EXPECT_EQ(Board().Get<std::int64_t>("ko"), 1);
  EXPECT_EQ(Board().Get<std::int64_t>("post"), 2);
}

TEST_F(PrePostConditionsTest, OnHaltedRunsWhenHaltedButNotWhenTheNodeFailsByItself) {
  // Given a ReactiveSequence whose action carries _onHalted, and a second one that fails
  // by itself (tree 45),
  LoadMain(R"(<Sequence name="seq">
      <ReactiveSequence name="rs">
        <TestCondition name="gate" script="SUCCESS,FAILURE"/>
        <TestAction name="a" script="RUNNING" _onHalted="halted := halted + 1"
                    _onFailure="failed := 1"/>
      </ReactiveSequence>
    </Sequence>)");
  Board().Set("halted", 0);
  Board().Set("failed", 0);
  // tick | root    | halted | failed
  // 1    | RUNNING | 0      | 0
  // 2    | FAILURE | 1      | 0       (a halted by the failing gate: _onHalted, no _onFailure)
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Board().Get<std::int64_t>("halted"), 0);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Board().Get<std::int64_t>("halted"), 1);
  EXPECT_EQ(Board().Get<std::int64_t>("failed"), 0);
}

TEST_F(PrePostConditionsTest, OnHaltedRunsAfterTheChildrenWereHalted) {
  // Given _onHalted on a Sequence and on its running child, both recording the order,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="gate" script="SUCCESS,FAILURE"/>
      <Sequence name="seq" _onHalted="order := order .. 'seq'">
        <TestAction name="a" script="RUNNING" _onHalted="order := order .. 'a,'"/>
      </Sequence>
    </ReactiveSequence>)");
  Board().Set("order", std::string());
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  // then the child's script ran first (BT.CPP: _onHalted after the node's own halt()).
  EXPECT_EQ(Board().Get<std::string>("order"), "a,seq");
}

TEST_F(PrePostConditionsTest, OnHaltedDoesNotRunForANodeThatWasNotRunning) {
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="gate" script="SUCCESS,FAILURE"/>
      <AlwaysSuccess name="done" _onHalted="halted := 1"/>
      <TestAction name="a" script="RUNNING"/>
    </ReactiveSequence>)");
  Board().Set("halted", 0);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  // `done` was only reset, never halted.
  EXPECT_EQ(Board().Get<std::int64_t>("halted"), 0);
}

TEST_F(PrePostConditionsTest, PostConditionsRunAfterAPreConditionDecided) {
  // BT.CPP 4.10 runs checkPostConditions for every completed result, decided or ticked.
  LoadMain(R"(<AlwaysFailure name="f" _successIf="true" _onSuccess="ok := 1" _post="p := 1"/>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Board().Get<std::int64_t>("ok"), 1);
  EXPECT_EQ(Board().Get<std::int64_t>("p"), 1);
}

TEST_F(PrePostConditionsTest, SkippedRootReturnsSkippedAndChangesNothing) {
  LoadMain(R"(<AlwaysSuccess name="s" _skipIf="true" _post="p := 1"/>)");
  // tick | root    | changes
  // 1    | SKIPPED | (none; no post-condition for SKIPPED)
  EXPECT_EQ(Tick(), NodeStatus::kSkipped);
  EXPECT_EQ(Changes(), List{});
  EXPECT_FALSE(Board().Get<std::int64_t>("p").has_value());
}

}  // namespace
}  // namespace talon::bt
