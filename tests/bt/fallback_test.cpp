// Fallback: order, success at the first success, failure when all fail, halting, SKIPPED.
#include <gtest/gtest.h>

#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

class FallbackTest : public TreeTest {};

TEST_F(FallbackTest, SucceedsAtTheFirstSuccessWithoutTickingLaterChildren) {
  // Given a Fallback whose first child fails and whose second runs, then succeeds,
  LoadMain(R"(<Fallback name="fb">
      <AlwaysFailure name="f1"/>
      <TestAction name="a2" script="RUNNING,SUCCESS"/>
      <TestAction name="a3" script="SUCCESS"/>
    </Fallback>)");
  // when ticked, then it resumes at a2 (f1 not re-ticked) and a3 is never ticked:
  // tick | root    | changes
  // 1    | RUNNING | fb I->R, f1 I->F, a2 I->R
  // 2    | SUCCESS | a2 R->S, f1 F->I, a2 S->I, fb R->S, fb S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"fb I->R", "f1 I->F", "a2 I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"a2 R->S", "f1 F->I", "a2 S->I", "fb R->S", "fb S->I"}));
}

TEST_F(FallbackTest, FailsWhenEveryChildFails) {
  // Given a Fallback of two failing children,
  LoadMain(R"(<Fallback name="fb">
      <AlwaysFailure name="f1"/>
      <TestAction name="f2" script="FAILURE"/>
    </Fallback>)");
  // when ticked, then both are tried in order:
  // tick | root    | changes
  // 1    | FAILURE | fb I->R, f1 I->F, f2 I->F, f1 F->I, f2 F->I, fb R->F, fb F->I
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"fb I->R", "f1 I->F", "f2 I->F", "f1 F->I", "f2 F->I", "fb R->F", "fb F->I"}));
}

TEST_F(FallbackTest, HaltedByReactiveParentHaltsTheRunningChildAndRestartsFromTheFirst) {
  // Given a Fallback with a running second child under a ReactiveSequence whose condition
  // fails on the second tick,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="c" script="SUCCESS,FAILURE,SUCCESS"/>
      <Fallback name="fb">
        <TestAction name="f1" script="FAILURE"/>
        <TestAction name="a2" script="RUNNING,SUCCESS"/>
      </Fallback>
    </ReactiveSequence>)");
  // when ticked, then the halt resets f1, halts a2 (rewinding it), then fb, and the next run
  // ticks f1 again and a2 from the start of its list:
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, c I->S, fb I->R, f1 I->F, a2 I->R, c S->I
  // 2    | FAILURE | c I->F, c F->I, f1 F->I, a2 R->I, fb R->I, rs R->F, rs F->I
  // 3    | RUNNING | rs I->R, c I->S, fb I->R, f1 I->F, a2 I->R, c S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "fb I->R", "f1 I->F", "a2 I->R", "c S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"c I->F", "c F->I", "f1 F->I", "a2 R->I", "fb R->I", "rs R->F", "rs F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "fb I->R", "f1 I->F", "a2 I->R", "c S->I"}));
}

TEST_F(FallbackTest, SkippedChildrenAreSteppedOverAndAllSkippedIsSkipped) {
  // Given a Fallback whose children are all skipped,
  LoadMain(R"(<Fallback name="fb">
      <AlwaysSuccess name="s1" _skipIf="true"/>
      <AlwaysSuccess name="s2" _skipIf="true"/>
    </Fallback>)");
  // when ticked, then it returns SKIPPED and the leaves never change:
  // tick | root    | changes
  // 1    | SKIPPED | fb I->R
  EXPECT_EQ(Tick(), NodeStatus::kSkipped);
  EXPECT_EQ(Changes(), (List{"fb I->R"}));
}

TEST_F(FallbackTest, SkippedChildDoesNotCountAsFailureOrSuccess) {
  // Given a Fallback with a skipped first child and a failing second,
  LoadMain(R"(<Fallback name="fb">
      <AlwaysSuccess name="s1" _skipIf="true"/>
      <AlwaysFailure name="f2"/>
    </Fallback>)");
  // when ticked, then it fails (the skipped success is not a success):
  // tick | root    | changes
  // 1    | FAILURE | fb I->R, f2 I->F, f2 F->I, fb R->F, fb F->I
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"fb I->R", "f2 I->F", "f2 F->I", "fb R->F", "fb F->I"}));
}

TEST_F(FallbackTest, DeclaresNoPortsAndNeedsAChild) {
  EXPECT_TRUE(factory_.Find("Fallback")->ports.empty());
  const LoadError error = test::LoadErrorOf(factory_, test::MainTree(R"(<Fallback name="fb"/>)"));
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("Fallback needs at least 1 child, has 0"),
            std::string::npos)
      << error.what();
}

}  // namespace
}  // namespace talon::bt
