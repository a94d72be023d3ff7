// Sequence and SequenceWithMemory: order, resumption, restart after failure, halting, SKIPPED.
#include <gtest/gtest.h>

#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

class SequenceTest : public TreeTest {};

TEST_F(SequenceTest, ResumesAtRunningChildWithoutRetickingEarlierOnes) {
  // Given a Sequence whose second child runs for one tick,
  LoadMain(R"(<Sequence name="seq">
      <TestAction name="a1" script="SUCCESS"/>
      <TestAction name="a2" script="RUNNING,SUCCESS"/>
      <TestAction name="a3" script="SUCCESS"/>
    </Sequence>)");
  // when ticked twice, then a1 is ticked only on the first tick:
  // tick | root    | changes
  // 1    | RUNNING | seq I->R, a1 I->S, a2 I->R
  // 2    | SUCCESS | a2 R->S, a3 I->S, a1 S->I, a2 S->I, a3 S->I, seq R->S, seq S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"seq I->R", "a1 I->S", "a2 I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(),
            (List{"a2 R->S", "a3 I->S", "a1 S->I", "a2 S->I", "a3 S->I", "seq R->S", "seq S->I"}));
}

TEST_F(SequenceTest, FailureEndsTheRunAndTheNextRunStartsAtTheFirstChild) {
  // Given a Sequence whose second child runs and then fails,
  LoadMain(R"(<Sequence name="seq">
      <TestAction name="a1" script="SUCCESS"/>
      <TestAction name="a2" script="RUNNING,FAILURE"/>
      <TestAction name="a3" script="SUCCESS"/>
    </Sequence>)");
  // when ticked three times, then a3 is never ticked, and the third tick starts again at a1;
  // a2 finished (not halted), so it does not rewind and fails at once:
  // tick | root    | changes
  // 1    | RUNNING | seq I->R, a1 I->S, a2 I->R
  // 2    | FAILURE | a2 R->F, a1 S->I, a2 F->I, seq R->F, seq F->I
  // 3    | FAILURE | seq I->R, a1 I->S, a2 I->F, a1 S->I, a2 F->I, seq R->F, seq F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"seq I->R", "a1 I->S", "a2 I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"a2 R->F", "a1 S->I", "a2 F->I", "seq R->F", "seq F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"seq I->R", "a1 I->S", "a2 I->F", "a1 S->I", "a2 F->I", "seq R->F", "seq F->I"}));
}

TEST_F(SequenceTest, HaltedByReactiveParentResetsChildrenAndRewindsTheRunningAction) {
  // Given a Sequence under a ReactiveSequence whose condition fails on the second tick,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="c" script="SUCCESS,FAILURE,SUCCESS"/>
      <Sequence name="seq">
        <TestAction name="a1" script="SUCCESS"/>
        <TestAction name="a2" script="RUNNING,RUNNING,SUCCESS"/>
      </Sequence>
    </ReactiveSequence>)");
  // when ticked, then the halt resets a1 and halts a2 (children in index order, then seq), a2
  // rewinds, and the next run starts again at a1 with a2 at the start of its list:
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, c I->S, seq I->R, a1 I->S, a2 I->R, c S->I
  // 2    | FAILURE | c I->F, c F->I, a1 S->I, a2 R->I, seq R->I, rs R->F, rs F->I
  // 3    | RUNNING | rs I->R, c I->S, seq I->R, a1 I->S, a2 I->R, c S->I
  // 4    | RUNNING | c I->S, c S->I                      (a2 at entry 2: RUNNING)
  // 5    | SUCCESS | c I->S, a2 R->S, a1 S->I, a2 S->I, seq R->S, c S->I, seq S->I, rs R->S,
  //      |         | rs S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "seq I->R", "a1 I->S", "a2 I->R", "c S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"c I->F", "c F->I", "a1 S->I", "a2 R->I", "seq R->I", "rs R->F", "rs F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "seq I->R", "a1 I->S", "a2 I->R", "c S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"c I->S", "c S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"c I->S", "a2 R->S", "a1 S->I", "a2 S->I", "seq R->S", "c S->I",
                             "seq S->I", "rs R->S", "rs S->I"}));
}

TEST_F(SequenceTest, TreeHaltResetsEveryNodeToIdle) {
  // Given a Sequence with a running child,
  LoadMain(R"(<Sequence name="seq">
      <TestAction name="a1" script="SUCCESS"/>
      <TestAction name="a2" script="RUNNING,SUCCESS"/>
    </Sequence>)");
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  Changes();
  // when the tree is halted,
  tree_->Halt();
  // then a1 is reset, a2 halted, seq halted; the next run restarts a1 and a2's list:
  // tick  | root    | changes
  // halt  |         | a1 S->I, a2 R->I, seq R->I
  // 2     | RUNNING | seq I->R, a1 I->S, a2 I->R
  EXPECT_EQ(Changes(), (List{"a1 S->I", "a2 R->I", "seq R->I"}));
  for (const auto& node : tree_->nodes())
    EXPECT_EQ(node->status(), NodeStatus::kIdle);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"seq I->R", "a1 I->S", "a2 I->R"}));
}

TEST_F(SequenceTest, SkippedChildrenAreSteppedOverAndAllSkippedIsSkipped) {
  // Given a Sequence whose first child is skipped, and one where all are,
  LoadMain(R"(<Sequence name="outer">
      <Sequence name="some">
        <TestAction name="k1" script="SUCCESS" _skipIf="true"/>
        <TestAction name="a1" script="SUCCESS"/>
      </Sequence>
      <Sequence name="all">
        <TestAction name="k2" script="FAILURE" _skipIf="true"/>
        <TestAction name="k3" script="FAILURE" _skipIf="true"/>
      </Sequence>
    </Sequence>)");
  // when ticked once, then SKIPPED never appears as a status: the skipped leaves stay IDLE,
  // "all" sets RUNNING at the top of its tick and returns SKIPPED (not stored), and "outer"
  // succeeds because "some" succeeded, resetting (halting) "all" at the end:
  // tick | root    | changes
  // 1    | SUCCESS | outer I->R, some I->R, a1 I->S, a1 S->I, some R->S, all I->R,
  //      |         | some S->I, all R->I, outer R->S, outer S->I
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"outer I->R", "some I->R", "a1 I->S", "a1 S->I", "some R->S",
                             "all I->R", "some S->I", "all R->I", "outer R->S", "outer S->I"}));
}

TEST_F(SequenceTest, AllChildrenSkippedReturnsSkippedToTheTree) {
  // Given a Sequence root whose only children are skipped,
  LoadMain(R"(<Sequence name="seq">
      <AlwaysFailure name="f1" _skipIf="true"/>
      <AlwaysFailure name="f2" _skipIf="true"/>
    </Sequence>)");
  // when ticked twice, then the tick returns SKIPPED, the root keeps RUNNING (tree 35):
  // tick | root    | changes
  // 1    | SKIPPED | seq I->R
  // 2    | SKIPPED | (none)
  EXPECT_EQ(Tick(), NodeStatus::kSkipped);
  EXPECT_EQ(Changes(), (List{"seq I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kSkipped);
  EXPECT_EQ(Changes(), List{});
}

TEST_F(SequenceTest, DeclaresNoPortsAndRejectsAttributes) {
  // Given the Sequence type, then it has no ports, and an attribute is an unknown port.
  EXPECT_TRUE(factory_.Find("Sequence")->ports.empty());
  const LoadError error = test::LoadErrorOf(
      factory_,
      test::MainTree(R"(<Sequence name="seq" succes_count="2"><AlwaysSuccess/></Sequence>)"));
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("unknown port 'succes_count' on Sequence"),
            std::string::npos)
      << error.what();
}

class SequenceWithMemoryTest : public TreeTest {};

TEST_F(SequenceWithMemoryTest, YieldsAfterEachChildThatSucceedsAtOnce) {
  // Given a SequenceWithMemory of three leaves that succeed at once,
  LoadMain(R"(<SequenceWithMemory name="seq">
      <AlwaysSuccess name="s1"/>
      <AlwaysSuccess name="s2"/>
      <AlwaysSuccess name="s3"/>
    </SequenceWithMemory>)");
  // when ticked, then it takes three ticks (BT.CPP's wake-up yield, conformance item 5):
  // tick | root    | changes
  // 1    | RUNNING | seq I->R, s1 I->S
  // 2    | RUNNING | s2 I->S
  // 3    | SUCCESS | s3 I->S, s1 S->I, s2 S->I, s3 S->I, seq R->S, seq S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"seq I->R", "s1 I->S"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"s2 I->S"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"s3 I->S", "s1 S->I", "s2 S->I", "s3 S->I", "seq R->S", "seq S->I"}));
}

TEST_F(SequenceWithMemoryTest, ResumesAtTheFailedChildOnTheNextRun) {
  // Given a SequenceWithMemory whose second child fails once, then succeeds,
  LoadMain(R"(<SequenceWithMemory name="seq">
      <TestAction name="a1" script="RUNNING,SUCCESS"/>
      <TestAction name="a2" script="FAILURE,SUCCESS"/>
    </SequenceWithMemory>)");
  // when ticked, then the second run does not tick a1 again (a1 keeps its SUCCESS):
  // tick | root    | changes
  // 1    | RUNNING | seq I->R, a1 I->R
  // 2    | FAILURE | a1 R->S, a2 I->F, a2 F->I, seq R->F, seq F->I
  // 3    | SUCCESS | seq I->R, a2 I->S, a1 S->I, a2 S->I, seq R->S, seq S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"seq I->R", "a1 I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"a1 R->S", "a2 I->F", "a2 F->I", "seq R->F", "seq F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"seq I->R", "a2 I->S", "a1 S->I", "a2 S->I", "seq R->S", "seq S->I"}));
}

TEST_F(SequenceWithMemoryTest, HaltKeepsThePosition) {
  // Given a SequenceWithMemory under a ReactiveSequence whose condition fails on tick 3,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="c" script="SUCCESS,SUCCESS,FAILURE,SUCCESS"/>
      <SequenceWithMemory name="seq">
        <TestAction name="a1" script="SUCCESS"/>
        <TestAction name="a2" script="RUNNING,SUCCESS"/>
      </SequenceWithMemory>
    </ReactiveSequence>)");
  // when ticked, then after the halt it resumes at a2 (conformance item 6), with a2 rewound:
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, c I->S, seq I->R, a1 I->S, c S->I        (yield after a1)
  // 2    | RUNNING | c I->S, a2 I->R, c S->I
  // 3    | FAILURE | c I->F, c F->I, a1 S->I, a2 R->I, seq R->I, rs R->F, rs F->I
  // 4    | RUNNING | rs I->R, c I->S, seq I->R, a2 I->R, c S->I        (a1 not ticked)
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "seq I->R", "a1 I->S", "c S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"c I->S", "a2 I->R", "c S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"c I->F", "c F->I", "a1 S->I", "a2 R->I", "seq R->I", "rs R->F", "rs F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "c I->S", "seq I->R", "a2 I->R", "c S->I"}));
}

TEST_F(SequenceWithMemoryTest, DeclaresNoPorts) {
  EXPECT_TRUE(factory_.Find("SequenceWithMemory")->ports.empty());
  EXPECT_EQ(factory_.Find("SequenceWithMemory")->min_children, 1);
  EXPECT_EQ(factory_.Find("SequenceWithMemory")->max_children, -1);
}

TEST_F(SequenceWithMemoryTest, AllChildrenSkippedIsSkipped) {
  LoadMain(
      R"(<SequenceWithMemory name="seq"><AlwaysFailure name="f" _skipIf="true"/></SequenceWithMemory>)");
  EXPECT_EQ(Tick(), NodeStatus::kSkipped);
}

}  // namespace
}  // namespace talon::bt
