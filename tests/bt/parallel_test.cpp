// Parallel (success_count, failure_count) and ParallelAll (max_failures): thresholds checked
// per child, completed children not re-ticked, the rest halted on completion.
#include <gtest/gtest.h>

#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

class ParallelTest : public TreeTest {};

TEST_F(ParallelTest, DefaultNeedsEveryChildAndDoesNotRetickCompletedOnes) {
  // Given a default Parallel (success_count=-1: all) of two actions of different lengths,
  LoadMain(R"(<Parallel name="par">
      <TestAction name="a1" script="RUNNING,SUCCESS,FAILURE"/>
      <TestAction name="a2" script="RUNNING,RUNNING,SUCCESS"/>
    </Parallel>)");
  // when ticked, then a1 is not ticked after it succeeded (its FAILURE never shows):
  // tick | root    | changes
  // 1    | RUNNING | par I->R, a1 I->R, a2 I->R
  // 2    | RUNNING | a1 R->S
  // 3    | SUCCESS | a2 R->S, a1 S->I, a2 S->I, par R->S, par S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"par I->R", "a1 I->R", "a2 I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"a1 R->S"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"a2 R->S", "a1 S->I", "a2 S->I", "par R->S", "par S->I"}));
}

TEST_F(ParallelTest, FailingChildHaltsRunningSiblings) {
  // Given failure_count=1 and a sibling that fails on tick 2,
  LoadMain(R"(<Parallel name="par">
      <TestAction name="a1" script="RUNNING,RUNNING,SUCCESS"/>
      <TestAction name="f" script="RUNNING,FAILURE"/>
    </Parallel>)");
  // when ticked, then a1 is halted (and rewound) when f fails; the next run restarts it:
  // tick | root    | changes
  // 1    | RUNNING | par I->R, a1 I->R, f I->R
  // 2    | FAILURE | f R->F, a1 R->I, f F->I, par R->F, par F->I
  // 3    | FAILURE | par I->R, a1 I->R, f I->F, a1 R->I, f F->I, par R->F, par F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"par I->R", "a1 I->R", "f I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"f R->F", "a1 R->I", "f F->I", "par R->F", "par F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"par I->R", "a1 I->R", "f I->F", "a1 R->I", "f F->I", "par R->F", "par F->I"}));
}

TEST_F(ParallelTest, ThresholdIsCheckedAfterEachChild) {
  // Given success_count=2 and three children that succeed at once,
  LoadMain(R"(<Parallel name="par" success_count="2">
      <AlwaysSuccess name="a1"/>
      <AlwaysSuccess name="a2"/>
      <AlwaysSuccess name="a3"/>
    </Parallel>)");
  // when ticked, then a3 is never ticked (tree 13):
  // tick | root    | changes
  // 1    | SUCCESS | par I->R, a1 I->S, a2 I->S, a1 S->I, a2 S->I, par R->S, par S->I
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(),
            (List{"par I->R", "a1 I->S", "a2 I->S", "a1 S->I", "a2 S->I", "par R->S", "par S->I"}));
}

TEST_F(ParallelTest, FailsAsSoonAsSuccessBecomesImpossible) {
  // Given success_count=2 of 2 and failure_count=2, the first child failing at once,
  LoadMain(R"(<Parallel name="par" success_count="2" failure_count="2">
      <AlwaysFailure name="f1"/>
      <TestAction name="a2" script="RUNNING"/>
    </Parallel>)");
  // when ticked, then it fails before a2 is ticked: 2 - 1 failures < 2 successes needed:
  // tick | root    | changes
  // 1    | FAILURE | par I->R, f1 I->F, f1 F->I, par R->F, par F->I
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"par I->R", "f1 I->F", "f1 F->I", "par R->F", "par F->I"}));
}

TEST_F(ParallelTest, HaltForgetsCompletedChildren) {
  // Given a Parallel with one finished and one running child, halted by a ReactiveSequence,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="c" script="SUCCESS,FAILURE,SUCCESS"/>
      <Parallel name="par">
        <TestAction name="a1" script="SUCCESS"/>
        <TestAction name="a2" script="RUNNING"/>
      </Parallel>
    </ReactiveSequence>)");
  // when ticked, then after the halt a1 is ticked again (the completed list was cleared):
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, c I->S, par I->R, a1 I->S, a2 I->R, c S->I
  // 2    | FAILURE | c I->F, c F->I, a1 S->I, a2 R->I, par R->I, rs R->F, rs F->I
  // 3    | RUNNING | rs I->R, c I->S, par I->R, a1 I->S, a2 I->R, c S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "par I->R", "a1 I->S", "a2 I->R", "c S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"c I->F", "c F->I", "a1 S->I", "a2 R->I", "par R->I", "rs R->F", "rs F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "par I->R", "a1 I->S", "a2 I->R", "c S->I"}));
}

TEST_F(ParallelTest, SkippedChildrenCountTowardSuccessOnlyForNegativeCounts) {
  // Given two Parallels with one skipped and one succeeding child, success_count -1 and 2,
  LoadMain(R"(<Sequence name="seq">
      <Parallel name="neg" success_count="-1">
        <AlwaysSuccess name="k1" _skipIf="true"/>
        <AlwaysSuccess name="s1"/>
      </Parallel>
      <Parallel name="pos" success_count="2">
        <AlwaysSuccess name="k2" _skipIf="true"/>
        <TestAction name="s2" script="SUCCESS"/>
      </Parallel>
    </Sequence>)");
  // when ticked, then "neg" succeeds (1 success + 1 skipped >= 2) and "pos" keeps RUNNING
  // (tree 16):
  // tick | root    | changes
  // 1    | RUNNING | seq I->R, neg I->R, s1 I->S, s1 S->I, neg R->S, pos I->R, s2 I->S
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"seq I->R", "neg I->R", "s1 I->S", "s1 S->I", "neg R->S", "pos I->R",
                             "s2 I->S"}));
}

TEST_F(ParallelTest, PortsAreIntCountsWithDefaults) {
  // Given the Parallel type, then its ports are ints with BT.CPP's defaults,
  const PortInfo* success = test::PortOf(factory_, "Parallel", "success_count");
  const PortInfo* failure = test::PortOf(factory_, "Parallel", "failure_count");
  ASSERT_TRUE(success && failure);
  EXPECT_EQ(success->type, &TypeOf<int>());
  EXPECT_EQ(success->default_text, "-1");
  EXPECT_EQ(failure->type, &TypeOf<int>());
  EXPECT_EQ(failure->default_text, "1");
  EXPECT_EQ(success->direction, PortDirection::kInput);
  // and a threshold above the number of children is a load error naming the node,
  const LoadError error =
      test::LoadErrorOf(factory_, test::MainTree(R"(<Parallel name="par" success_count="3">
      <AlwaysSuccess/><AlwaysSuccess/>
    </Parallel>)"));
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("par"), std::string::npos) << error.what();
  EXPECT_EQ(error.diagnostics()[0].location.line, 3);
  // and a count that is not an integer is a load error at the attribute.
  const LoadError bad = test::LoadErrorOf(
      factory_,
      test::MainTree(R"(<Parallel name="par" failure_count="one"><AlwaysSuccess/></Parallel>)"));
  ASSERT_FALSE(bad.diagnostics().empty());
  EXPECT_NE(bad.diagnostics()[0].message.find("port 'failure_count' of Parallel expects int"),
            std::string::npos)
      << bad.what();
  EXPECT_EQ(bad.diagnostics()[0].location.column, 22);
}

class ParallelAllTest : public TreeTest {};

TEST_F(ParallelAllTest, WaitsForEveryChildThenFailsIfEnoughFailed) {
  // Given max_failures=1, one child failing at once and one running for a tick,
  LoadMain(R"(<ParallelAll name="par" max_failures="1">
      <AlwaysFailure name="f"/>
      <TestAction name="a" script="RUNNING,SUCCESS"/>
    </ParallelAll>)");
  // when ticked, then it waits for a before failing, and f is not re-ticked:
  // tick | root    | changes
  // 1    | RUNNING | par I->R, f I->F, a I->R
  // 2    | FAILURE | a R->S, f F->I, a S->I, par R->F, par F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"par I->R", "f I->F", "a I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"a R->S", "f F->I", "a S->I", "par R->F", "par F->I"}));
}

TEST_F(ParallelAllTest, MinusOneNeedsEveryChildToFail) {
  LoadMain(R"(<ParallelAll name="par" max_failures="-1">
      <AlwaysFailure name="f"/>
      <AlwaysSuccess name="s"/>
    </ParallelAll>)");
  // tick | root    | changes
  // 1    | SUCCESS | par I->R, f I->F, s I->S, f F->I, s S->I, par R->S, par S->I
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(),
            (List{"par I->R", "f I->F", "s I->S", "f F->I", "s S->I", "par R->S", "par S->I"}));
}

TEST_F(ParallelAllTest, HaltHaltsRunningChildrenAndForgetsFailures) {
  // Given a ParallelAll with a failed and a running child, halted by its reactive parent,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="c" script="SUCCESS,FAILURE,SUCCESS"/>
      <ParallelAll name="par" max_failures="1">
        <TestAction name="f" script="FAILURE,SUCCESS"/>
        <TestAction name="a" script="RUNNING,SUCCESS"/>
      </ParallelAll>
    </ReactiveSequence>)");
  // when ticked, then the next run counts no failure from before the halt:
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, c I->S, par I->R, f I->F, a I->R, c S->I
  // 2    | FAILURE | c I->F, c F->I, f F->I, a R->I, par R->I, rs R->F, rs F->I
  // 3    | RUNNING | rs I->R, c I->S, par I->R, f I->S, a I->R, c S->I
  // 4    | SUCCESS | c I->S, a R->S, f S->I, a S->I, par R->S, c S->I, par S->I, rs R->S,
  //      |         | rs S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "par I->R", "f I->F", "a I->R", "c S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"c I->F", "c F->I", "f F->I", "a R->I", "par R->I", "rs R->F", "rs F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "par I->R", "f I->S", "a I->R", "c S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"c I->S", "a R->S", "f S->I", "a S->I", "par R->S", "c S->I",
                             "par S->I", "rs R->S", "rs S->I"}));
}

TEST_F(ParallelAllTest, MaxFailuresIsAnIntPortDefaultingToOne) {
  const PortInfo* port = test::PortOf(factory_, "ParallelAll", "max_failures");
  ASSERT_NE(port, nullptr);
  EXPECT_EQ(port->type, &TypeOf<int>());
  EXPECT_EQ(port->default_text, "1");
  const LoadError error =
      test::LoadErrorOf(factory_, test::MainTree(R"(<ParallelAll name="par" max_failures="5">
      <AlwaysSuccess/>
    </ParallelAll>)"));
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("par"), std::string::npos) << error.what();
}

TEST_F(ParallelTest, ThresholdsOutOfRangeAreLoadErrorsOrRunTimeFaults) {
  // A literal count beyond the children, negative or positive, is a load error,
  for (const std::string counts : {R"(success_count="-5")", R"(failure_count="3")"}) {
    const LoadError error =
        test::LoadErrorOf(factory_, test::MainTree("<Parallel name=\"par\" " + counts +
                                                   "><AlwaysSuccess/><AlwaysSuccess/></Parallel>"));
    EXPECT_FALSE(error.diagnostics().empty()) << counts;
  }
  // and a count read from the blackboard is checked when ticked: a clean FAILURE.
  LoadMain(R"(<Parallel name="par" success_count="{n}">
      <TestAction name="a" script="RUNNING"/>
      <AlwaysSuccess name="b"/>
    </Parallel>)");
  Board().Set("n", 5);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  ASSERT_TRUE(tree_->last_error().has_value());
  EXPECT_EQ(tree_->last_error()->path, "par");
  Board().Set("n", 1);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);  // b's success is enough
}

TEST_F(ParallelTest, SkippedChildrenMeetANegativeThreshold) {
  // BT.CPP checks the threshold inside the loop: with success_count=-1, one skipped child of
  // one is "all succeeded or skipped", so SUCCESS (not SKIPPED).
  LoadMain(R"(<Parallel name="par"><AlwaysFailure name="f" _skipIf="true"/></Parallel>)");
  // tick | root    | changes
  // 1    | SUCCESS | par I->R, par R->S, par S->I
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"par I->R", "par R->S", "par S->I"}));
}

TEST_F(ParallelAllTest, AllChildrenSkippedIsSkipped) {
  LoadMain(R"(<ParallelAll name="par"><AlwaysFailure name="f" _skipIf="true"/></ParallelAll>)");
  // tick | root    | changes
  // 1    | SKIPPED | par I->R
  EXPECT_EQ(Tick(), NodeStatus::kSkipped);
  EXPECT_EQ(Changes(), (List{"par I->R"}));
}

}  // namespace
}  // namespace talon::bt
