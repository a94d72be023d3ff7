// Inverter, ForceSuccess, ForceFailure, RetryUntilSuccessful, Repeat, KeepRunningUntilFailure,
// RunOnce and Precondition: results, counting, yielding, halting and their ports.
#include <gtest/gtest.h>

#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

class DecoratorTest : public TreeTest {};

// ---- Inverter, ForceSuccess, ForceFailure

TEST_F(DecoratorTest, InverterSwapsSuccessAndFailureAndPassesRunning) {
  // Given an Inverter over an action that runs, succeeds, then fails,
  LoadMain(
      R"(<Inverter name="inv"><TestAction name="a" script="RUNNING,SUCCESS,FAILURE"/></Inverter>)");
  // when ticked, then the completed child is reset before the Inverter reports:
  // tick | root    | changes
  // 1    | RUNNING | inv I->R, a I->R
  // 2    | FAILURE | a R->S, a S->I, inv R->F, inv F->I
  // 3    | SUCCESS | inv I->R, a I->F, a F->I, inv R->S, inv S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"inv I->R", "a I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"a R->S", "a S->I", "inv R->F", "inv F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"inv I->R", "a I->F", "a F->I", "inv R->S", "inv S->I"}));
}

TEST_F(DecoratorTest, ForceSuccessAndForceFailureOverrideCompletedResults) {
  // Given ForceSuccess over a failure and ForceFailure over a success, in a Sequence,
  LoadMain(R"(<Sequence name="seq">
      <ForceSuccess name="fs"><AlwaysFailure name="f"/></ForceSuccess>
      <ForceFailure name="ff"><TestAction name="s" script="RUNNING,SUCCESS"/></ForceFailure>
    </Sequence>)");
  // when ticked, then RUNNING passes through and the results are forced:
  // tick | root    | changes
  // 1    | RUNNING | seq I->R, fs I->R, f I->F, f F->I, fs R->S, ff I->R, s I->R
  // 2    | FAILURE | s R->S, s S->I, ff R->F, fs S->I, ff F->I, seq R->F, seq F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(),
            (List{"seq I->R", "fs I->R", "f I->F", "f F->I", "fs R->S", "ff I->R", "s I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"s R->S", "s S->I", "ff R->F", "fs S->I", "ff F->I", "seq R->F", "seq F->I"}));
}

TEST_F(DecoratorTest, HaltingADecoratorHaltsItsRunningChild) {
  // Given Inverter, ForceSuccess and ForceFailure each over a running action, under a
  // ReactiveSequence whose gate fails on tick 2,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="gate" script="SUCCESS,FAILURE"/>
      <Parallel name="par">
        <Inverter name="inv"><TestAction name="a1" script="RUNNING"/></Inverter>
        <ForceSuccess name="fs"><TestAction name="a2" script="RUNNING"/></ForceSuccess>
        <ForceFailure name="ff"><TestAction name="a3" script="RUNNING"/></ForceFailure>
      </Parallel>
    </ReactiveSequence>)");
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  Changes();
  // when the gate fails, then each decorator halts its child first, then goes IDLE itself:
  // tick | root    | changes
  // 2    | FAILURE | gate I->F, gate F->I, a1 R->I, inv R->I, a2 R->I, fs R->I, a3 R->I,
  //      |         | ff R->I, par R->I, rs R->F, rs F->I
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"gate I->F", "gate F->I", "a1 R->I", "inv R->I", "a2 R->I", "fs R->I",
                             "a3 R->I", "ff R->I", "par R->I", "rs R->F", "rs F->I"}));
}

TEST_F(DecoratorTest, SimpleDecoratorsHaveNoPortsAndTakeExactlyOneChild) {
  for (const char* type : {"Inverter", "ForceSuccess", "ForceFailure", "KeepRunningUntilFailure"}) {
    const NodeManifest* manifest = factory_.Find(type);
    ASSERT_NE(manifest, nullptr) << type;
    EXPECT_TRUE(manifest->ports.empty()) << type;
    EXPECT_EQ(manifest->kind, NodeKind::kDecorator) << type;
    const LoadError error = test::LoadErrorOf(
        factory_, test::MainTree(std::string("<") + type + "><AlwaysSuccess/><AlwaysSuccess/></" +
                                 type + ">"));
    ASSERT_FALSE(error.diagnostics().empty());
    EXPECT_NE(
        error.diagnostics()[0].message.find(std::string(type) + " takes exactly 1 child, has 2"),
        std::string::npos)
        << error.what();
  }
}

// ---- RetryUntilSuccessful

TEST_F(DecoratorTest, RetryYieldsBetweenSynchronousFailuresAndGivesUpAfterTheLastAttempt) {
  // Given three attempts at an action that fails at once,
  LoadMain(R"(<RetryUntilSuccessful name="retry" num_attempts="3">
      <AlwaysFailure name="f"/>
    </RetryUntilSuccessful>)");
  // when ticked, then each attempt takes a tick (conformance item 5) and the third fails:
  // tick | root    | changes
  // 1    | RUNNING | retry I->R, f I->F, f F->I
  // 2    | RUNNING | f I->F, f F->I
  // 3    | FAILURE | f I->F, f F->I, retry R->F, retry F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"retry I->R", "f I->F", "f F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"f I->F", "f F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"f I->F", "f F->I", "retry R->F", "retry F->I"}));
}

TEST_F(DecoratorTest, RetryAfterARunningAttemptRetriesInTheSameTick) {
  // Given an action that runs, fails, then succeeds,
  LoadMain(R"(<RetryUntilSuccessful name="retry" num_attempts="3">
      <TestAction name="a" script="RUNNING,FAILURE,SUCCESS"/>
    </RetryUntilSuccessful>)");
  // when ticked, then the failure of a running attempt is retried at once (tree 30):
  // tick | root    | changes
  // 1    | RUNNING | retry I->R, a I->R
  // 2    | SUCCESS | a R->F, a F->I, a I->S, a S->I, retry R->S, retry S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"retry I->R", "a I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"a R->F", "a F->I", "a I->S", "a S->I", "retry R->S", "retry S->I"}));
}

TEST_F(DecoratorTest, RetryHaltedForgetsItsAttempts) {
  // Given two attempts, the first failing at once, the second running when a gate halts it,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="gate" script="SUCCESS,SUCCESS,FAILURE,SUCCESS"/>
      <RetryUntilSuccessful name="retry" num_attempts="2">
        <TestAction name="a" script="FAILURE,RUNNING"/>
      </RetryUntilSuccessful>
    </ReactiveSequence>)");
  // when ticked, then after the halt the count starts again: the failure on tick 4 is the
  // first of two attempts (RUNNING), not the third (FAILURE); a was rewound:
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, gate I->S, retry I->R, a I->F, a F->I, gate S->I
  // 2    | RUNNING | gate I->S, a I->R, gate S->I
  // 3    | FAILURE | gate I->F, gate F->I, a R->I, retry R->I, rs R->F, rs F->I
  // 4    | RUNNING | rs I->R, gate I->S, retry I->R, a I->F, a F->I, gate S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(),
            (List{"rs I->R", "gate I->S", "retry I->R", "a I->F", "a F->I", "gate S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"gate I->S", "a I->R", "gate S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"gate I->F", "gate F->I", "a R->I", "retry R->I", "rs R->F", "rs F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(),
            (List{"rs I->R", "gate I->S", "retry I->R", "a I->F", "a F->I", "gate S->I"}));
}

TEST_F(DecoratorTest, RetryNumAttemptsIsARequiredIntPort) {
  const PortInfo* port = test::PortOf(factory_, "RetryUntilSuccessful", "num_attempts");
  ASSERT_NE(port, nullptr);
  EXPECT_EQ(port->type, &TypeOf<int>());
  EXPECT_TRUE(port->required());
  const LoadError error = test::LoadErrorOf(
      factory_,
      test::MainTree(
          R"(<RetryUntilSuccessful name="retry"><AlwaysSuccess/></RetryUntilSuccessful>)"));
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find(
                "missing required port 'num_attempts' on RetryUntilSuccessful 'retry'"),
            std::string::npos)
      << error.what();
}

// ---- Repeat

TEST_F(DecoratorTest, RepeatRunsTheCyclesYieldingAfterSynchronousSuccesses) {
  LoadMain(R"(<Repeat name="rep" num_cycles="2"><AlwaysSuccess name="s"/></Repeat>)");
  // tick | root    | changes
  // 1    | RUNNING | rep I->R, s I->S, s S->I
  // 2    | SUCCESS | s I->S, s S->I, rep R->S, rep S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rep I->R", "s I->S", "s S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"s I->S", "s S->I", "rep R->S", "rep S->I"}));
}

TEST_F(DecoratorTest, RepeatFailsAtTheFirstFailedCycle) {
  LoadMain(
      R"(<Repeat name="rep" num_cycles="5"><TestAction name="a" script="SUCCESS,FAILURE"/></Repeat>)");
  // tick | root    | changes
  // 1    | RUNNING | rep I->R, a I->S, a S->I
  // 2    | FAILURE | a I->F, a F->I, rep R->F, rep F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rep I->R", "a I->S", "a S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"a I->F", "a F->I", "rep R->F", "rep F->I"}));
}

TEST_F(DecoratorTest, RepeatHaltedForgetsItsCount) {
  // Given two cycles, the first done when a gate halts the second,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="gate" script="SUCCESS,SUCCESS,FAILURE,SUCCESS"/>
      <Repeat name="rep" num_cycles="2">
        <TestAction name="a" script="SUCCESS,RUNNING"/>
      </Repeat>
    </ReactiveSequence>)");
  // when ticked, then after the halt a success is the first of two cycles again (RUNNING):
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, gate I->S, rep I->R, a I->S, a S->I, gate S->I
  // 2    | RUNNING | gate I->S, a I->R, gate S->I
  // 3    | FAILURE | gate I->F, gate F->I, a R->I, rep R->I, rs R->F, rs F->I
  // 4    | RUNNING | rs I->R, gate I->S, rep I->R, a I->S, a S->I, gate S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "gate I->S", "rep I->R", "a I->S", "a S->I", "gate S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"gate I->S", "a I->R", "gate S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(),
            (List{"gate I->F", "gate F->I", "a R->I", "rep R->I", "rs R->F", "rs F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "gate I->S", "rep I->R", "a I->S", "a S->I", "gate S->I"}));
}

TEST_F(DecoratorTest, RepeatNumCyclesIsARequiredIntPortReadFromTheBlackboard) {
  const PortInfo* port = test::PortOf(factory_, "Repeat", "num_cycles");
  ASSERT_NE(port, nullptr);
  EXPECT_EQ(port->type, &TypeOf<int>());
  EXPECT_TRUE(port->required());
  // Given num_cycles from {n} = 1, then one synchronous success completes the Repeat.
  LoadMain(R"(<Repeat name="rep" num_cycles="{n}"><AlwaysSuccess name="s"/></Repeat>)");
  Board().Set("n", 1);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
}

// ---- KeepRunningUntilFailure

TEST_F(DecoratorTest, KeepRunningUntilFailureRestartsTheChildUntilItFails) {
  LoadMain(R"(<KeepRunningUntilFailure name="k">
      <TestAction name="a" script="SUCCESS,RUNNING,SUCCESS,FAILURE"/>
    </KeepRunningUntilFailure>)");
  // tick | root    | changes
  // 1    | RUNNING | k I->R, a I->S, a S->I
  // 2    | RUNNING | a I->R
  // 3    | RUNNING | a R->S, a S->I
  // 4    | FAILURE | a I->F, a F->I, k R->F, k F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"k I->R", "a I->S", "a S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"a I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"a R->S", "a S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"a I->F", "a F->I", "k R->F", "k F->I"}));
}

TEST_F(DecoratorTest, KeepRunningUntilFailureHaltHaltsTheChild) {
  LoadMain(
      R"(<KeepRunningUntilFailure name="k"><TestAction name="a" script="RUNNING,FAILURE"/></KeepRunningUntilFailure>)");
  // tick | root    | changes
  // 1    | RUNNING | k I->R, a I->R
  // halt |         | a R->I, k R->I
  // 2    | RUNNING | k I->R, a I->R       (a rewound)
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  Changes();
  tree_->Halt();
  EXPECT_EQ(Changes(), (List{"a R->I", "k R->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"k I->R", "a I->R"}));
}

// ---- RunOnce

TEST_F(DecoratorTest, RunOnceRunsTheChildOnceThenSkips) {
  LoadMain(R"(<Sequence name="seq">
      <RunOnce name="once"><TestAction name="a" script="RUNNING,SUCCESS,FAILURE"/></RunOnce>
      <AlwaysSuccess name="s"/>
    </Sequence>)");
  // tick | root    | changes
  // 1    | RUNNING | seq I->R, once I->R, a I->R
  // 2    | SUCCESS | a R->S, a S->I, once R->S, s I->S, once S->I, s S->I, seq R->S, seq S->I
  // 3    | SUCCESS | seq I->R, s I->S, s S->I, seq R->S, seq S->I     (a never ticked again)
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"seq I->R", "once I->R", "a I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"a R->S", "a S->I", "once R->S", "s I->S", "once S->I", "s S->I",
                             "seq R->S", "seq S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"seq I->R", "s I->S", "s S->I", "seq R->S", "seq S->I"}));
}

TEST_F(DecoratorTest, RunOnceWithoutSkipRepeatsTheFirstResultWithoutTickingTheChild) {
  LoadMain(
      R"(<RunOnce name="once" then_skip="false"><TestAction name="a" script="FAILURE,SUCCESS"/></RunOnce>)");
  // tick | root    | changes
  // 1    | FAILURE | once I->R, a I->F, a F->I, once R->F, once F->I
  // 2    | FAILURE | once I->F, once F->I                       (tree 34)
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"once I->R", "a I->F", "a F->I", "once R->F", "once F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"once I->F", "once F->I"}));
}

TEST_F(DecoratorTest, RunOnceHaltedBeforeItsChildFinishedRunsItAgain) {
  LoadMain(R"(<RunOnce name="once"><TestAction name="a" script="RUNNING,SUCCESS"/></RunOnce>)");
  // tick | root    | changes
  // 1    | RUNNING | once I->R, a I->R
  // halt |         | a R->I, once R->I
  // 2    | RUNNING | once I->R, a I->R
  // 3    | SUCCESS | a R->S, a S->I, once R->S, once S->I
  // 4    | SKIPPED | (none)
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  Changes();
  tree_->Halt();
  EXPECT_EQ(Changes(), (List{"a R->I", "once R->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"once I->R", "a I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"a R->S", "a S->I", "once R->S", "once S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kSkipped);
  EXPECT_EQ(Changes(), List{});
}

TEST_F(DecoratorTest, RunOnceThenSkipIsABoolPortDefaultingToTrue) {
  const PortInfo* port = test::PortOf(factory_, "RunOnce", "then_skip");
  ASSERT_NE(port, nullptr);
  EXPECT_EQ(port->type, &TypeOf<bool>());
  EXPECT_EQ(port->default_text, "true");
  const LoadError error = test::LoadErrorOf(
      factory_, test::MainTree(R"(<RunOnce then_skip="maybe"><AlwaysSuccess/></RunOnce>)"));
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("then_skip"), std::string::npos) << error.what();
  EXPECT_NE(error.diagnostics()[0].message.find("bool"), std::string::npos) << error.what();
}

// ---- Precondition

TEST_F(DecoratorTest, PreconditionTicksTheChildOnlyWhenTheScriptHolds) {
  LoadMain(
      R"(<Precondition name="pre" if="go" else="SUCCESS"><TestAction name="a" script="FAILURE"/></Precondition>)");
  // go    | root    | changes
  // false | SUCCESS | pre I->S, pre S->I                (the else status; a not ticked)
  // true  | FAILURE | a I->F, a F->I, pre I->F, pre F->I
  // (BT.CPP's PreconditionNode::tick resets a finished child before returning, so the child's
  // reset comes before the Precondition's own status, as for SubTree and Inverter.)
  Board().Set("go", false);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"pre I->S", "pre S->I"}));
  Board().Set("go", true);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"a I->F", "a F->I", "pre I->F", "pre F->I"}));
}

TEST_F(DecoratorTest, PreconditionDoesNotRecheckWhileTheChildRuns) {
  LoadMain(
      R"(<Precondition name="pre" if="go"><TestAction name="a" script="RUNNING,SUCCESS"/></Precondition>)");
  // go    | root    | changes
  // true  | RUNNING | a I->R, pre I->R
  // false | SUCCESS | a R->S, a S->I, pre R->S, pre S->I     (started child runs to the end)
  // false | FAILURE | pre I->F, pre F->I                     (default else)
  Board().Set("go", true);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"a I->R", "pre I->R"}));
  Board().Set("go", false);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"a R->S", "a S->I", "pre R->S", "pre S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"pre I->F", "pre F->I"}));
}

TEST_F(DecoratorTest, PreconditionHaltHaltsTheRunningChild) {
  LoadMain(
      R"(<Precondition name="pre" if="true"><TestAction name="a" script="RUNNING,SUCCESS"/></Precondition>)");
  // tick | root    | changes
  // 1    | RUNNING | a I->R, pre I->R
  // halt |         | a R->I, pre R->I
  // 2    | RUNNING | a I->R, pre I->R      (a rewound)
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  Changes();
  tree_->Halt();
  EXPECT_EQ(Changes(), (List{"a R->I", "pre R->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"a I->R", "pre I->R"}));
}

TEST_F(DecoratorTest, PreconditionPortsAreAScriptAndAStatus) {
  const PortInfo* if_port = test::PortOf(factory_, "Precondition", "if");
  const PortInfo* else_port = test::PortOf(factory_, "Precondition", "else");
  ASSERT_TRUE(if_port && else_port);
  EXPECT_TRUE(if_port->required());
  EXPECT_EQ(else_port->default_text, "FAILURE");
  EXPECT_EQ(else_port->type, &TypeOf<NodeStatus>());
  const LoadError error = test::LoadErrorOf(
      factory_,
      test::MainTree(R"(<Precondition if="true" else="MAYBE"><AlwaysSuccess/></Precondition>)"));
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("'MAYBE' is not one of"), std::string::npos)
      << error.what();
}

TEST_F(DecoratorTest, RetryWithZeroAttemptsFailsWithoutTickingTheChild) {
  LoadMain(
      R"(<RetryUntilSuccessful name="r" num_attempts="0"><AlwaysSuccess name="s"/></RetryUntilSuccessful>)");
  // tick | root    | changes
  // 1    | FAILURE | r I->R, r R->F, r F->I
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"r I->R", "r R->F", "r F->I"}));
}

TEST_F(DecoratorTest, RepeatWithZeroCyclesSucceedsWithoutTickingTheChild) {
  LoadMain(R"(<Repeat name="r" num_cycles="0"><AlwaysFailure name="f"/></Repeat>)");
  // tick | root    | changes
  // 1    | SUCCESS | r I->R, r R->S, r S->I
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"r I->R", "r R->S", "r S->I"}));
}

TEST_F(DecoratorTest, RepeatMinusOneRepeatsForever) {
  LoadMain(R"(<Repeat name="r" num_cycles="-1"><AlwaysSuccess name="s"/></Repeat>)");
  for (int tick = 1; tick <= 20; ++tick)
    EXPECT_EQ(Tick(), NodeStatus::kRunning) << tick;
}

TEST_F(DecoratorTest, SkippedChildMakesTheDecoratorSkipped) {
  // Given each decorator over a skipped child, then the decorator returns SKIPPED.
  for (const std::string open :
       {"<Inverter>", "<ForceSuccess>", "<ForceFailure>",
        "<RetryUntilSuccessful num_attempts=\"3\">", "<Repeat num_cycles=\"3\">"}) {
    const std::string type = open.substr(1, open.find_first_of(" >") - 1);
    LoadMain(open + R"(<AlwaysFailure name="f" _skipIf="true"/></)" + type + ">");
    EXPECT_EQ(Tick(), NodeStatus::kSkipped) << type;
  }
}

TEST_F(DecoratorTest, KeepRunningUntilFailureOverASkippedChildKeepsRunning) {
  // BT.CPP's KeepRunningUntilFailureNode::tick has no SKIPPED case: it returns its own status,
  // the RUNNING it set at the top of the tick.
  LoadMain(
      R"(<KeepRunningUntilFailure name="k"><AlwaysFailure name="f" _skipIf="true"/></KeepRunningUntilFailure>)");
  // tick | root    | changes
  // 1    | RUNNING | k I->R
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"k I->R"}));
}

}  // namespace
}  // namespace talon::bt
