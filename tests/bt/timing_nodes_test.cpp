// Timeout, Delay and Sleep on the mission clock passed to Tree::TickOnce; nothing reads the
// wall clock, so the times below are exact.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

class TimingTest : public TreeTest {};

// ---- Timeout

TEST_F(TimingTest, TimeoutHaltsTheChildAndFailsAtTheDeadline) {
  // Given a 1000 ms Timeout over an action that never finishes,
  LoadMain(R"(<Timeout name="to" msec="1000"><TestAction name="a" script="RUNNING"/></Timeout>)");
  // when ticked at these mission times, then it fails on the first tick at the deadline:
  // t (s)  | root    | changes
  // 0.0    | RUNNING | to I->R, a I->R
  // 0.5    | RUNNING |
  // 0.999  | RUNNING |
  // 1.0    | FAILURE | a R->I, to R->F, to F->I
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"to I->R", "a I->R"}));
  EXPECT_EQ(Tick(0.5), NodeStatus::kRunning);
  EXPECT_EQ(Tick(0.999), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), List{});
  EXPECT_EQ(Tick(1.0), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"a R->I", "to R->F", "to F->I"}));
  EXPECT_FALSE(Node("to").failure_reason().empty());
}

TEST_F(TimingTest, TimeoutPassesTheResultOfAChildThatFinishesInTimeAndRestartsItsClock) {
  // Given a 1000 ms Timeout over an action that runs one tick, then succeeds (twice),
  LoadMain(
      R"(<Timeout name="to" msec="1000"><TestAction name="a" script="RUNNING,SUCCESS,RUNNING"/></Timeout>)");
  // when ticked, then the second run's deadline counts from its own start (t = 1):
  // t (s) | root    | changes
  // 0.0   | RUNNING | to I->R, a I->R
  // 0.75  | SUCCESS | a R->S, a S->I, to R->S, to S->I
  // 1.0   | RUNNING | to I->R, a I->R
  // 1.75  | RUNNING |                     (would have failed with the first run's clock)
  // 2.0   | FAILURE | a R->I, to R->F, to F->I
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"to I->R", "a I->R"}));
  EXPECT_EQ(Tick(0.75), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"a R->S", "a S->I", "to R->S", "to S->I"}));
  EXPECT_EQ(Tick(1.0), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"to I->R", "a I->R"}));
  EXPECT_EQ(Tick(1.75), NodeStatus::kRunning);
  EXPECT_EQ(Tick(2.0), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"a R->I", "to R->F", "to F->I"}));
}

TEST_F(TimingTest, TimeoutHaltedStopsItsClock) {
  // Given a running 1000 ms Timeout, halted at t = 0.5,
  LoadMain(R"(<Timeout name="to" msec="1000"><TestAction name="a" script="RUNNING"/></Timeout>)");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  Changes();
  tree_->Halt();
  // when started again at t = 5, then the deadline is t = 6, not "already past":
  // t (s) | root    | changes
  // halt  |         | a R->I, to R->I
  // 5.0   | RUNNING | to I->R, a I->R
  // 5.9   | RUNNING |
  // 6.0   | FAILURE | a R->I, to R->F, to F->I
  EXPECT_EQ(Changes(), (List{"a R->I", "to R->I"}));
  EXPECT_EQ(Tick(5.0), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"to I->R", "a I->R"}));
  EXPECT_EQ(Tick(5.9), NodeStatus::kRunning);
  EXPECT_EQ(Tick(6.0), NodeStatus::kFailure);
}

TEST_F(TimingTest, TimeoutOfARunningChildUnderASequenceHaltsOnlyThatBranch) {
  // Given a Sequence of a Timeout over a running action and a later action,
  LoadMain(R"(<Fallback name="fb">
      <Timeout name="to" msec="200"><TestAction name="slow" script="RUNNING"/></Timeout>
      <AlwaysSuccess name="plan_b"/>
    </Fallback>)");
  // t (s) | root    | changes
  // 0.0   | RUNNING | fb I->R, to I->R, slow I->R
  // 0.2   | SUCCESS | slow R->I, to R->F, plan_b I->S, to F->I, plan_b S->I, fb R->S, fb S->I
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"fb I->R", "to I->R", "slow I->R"}));
  EXPECT_EQ(Tick(0.2), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"slow R->I", "to R->F", "plan_b I->S", "to F->I", "plan_b S->I",
                             "fb R->S", "fb S->I"}));
}

TEST_F(TimingTest, TimeoutMsecIsARequiredUnsignedPort) {
  const PortInfo* port = test::PortOf(factory_, "Timeout", "msec");
  ASSERT_NE(port, nullptr);
  EXPECT_EQ(port->type, &TypeOf<unsigned>());
  EXPECT_TRUE(port->required());
  const LoadError error = test::LoadErrorOf(
      factory_, test::MainTree(R"(<Timeout msec="-5"><AlwaysSuccess/></Timeout>)"));
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("port 'msec' of Timeout expects unsigned"),
            std::string::npos)
      << error.what();
}

// ---- Delay

TEST_F(TimingTest, DelayWaitsThenTicksTheChild) {
  LoadMain(R"(<Delay name="d" delay_msec="500"><TestAction name="a" script="SUCCESS"/></Delay>)");
  // t (s) | root    | changes
  // 0.0   | RUNNING | d I->R
  // 0.49  | RUNNING |                      (a not ticked)
  // 0.5   | SUCCESS | a I->S, a S->I, d R->S, d S->I
  // 0.6   | RUNNING | d I->R               (the next run waits again)
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"d I->R"}));
  EXPECT_EQ(Tick(0.49), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), List{});
  EXPECT_EQ(Tick(0.5), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"a I->S", "a S->I", "d R->S", "d S->I"}));
  EXPECT_EQ(Tick(0.6), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"d I->R"}));
}

TEST_F(TimingTest, DelayHaltedRestartsTheWait) {
  LoadMain(R"(<Delay name="d" delay_msec="500"><TestAction name="a" script="RUNNING"/></Delay>)");
  // t (s) | root    | changes
  // 0.0   | RUNNING | d I->R
  // 0.5   | RUNNING | a I->R
  // halt  |         | a R->I, d R->I
  // 1.0   | RUNNING | d I->R
  // 1.4   | RUNNING |                      (still waiting: the wait restarted at 1.0)
  // 1.5   | RUNNING | a I->R
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(0.5), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"d I->R", "a I->R"}));
  tree_->Halt();
  EXPECT_EQ(Changes(), (List{"a R->I", "d R->I"}));
  EXPECT_EQ(Tick(1.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(1.4), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"d I->R"}));
  EXPECT_EQ(Tick(1.5), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"a I->R"}));
}

TEST_F(TimingTest, DelayMsecIsARequiredUnsignedPort) {
  const PortInfo* port = test::PortOf(factory_, "Delay", "delay_msec");
  ASSERT_NE(port, nullptr);
  EXPECT_EQ(port->type, &TypeOf<unsigned>());
  EXPECT_TRUE(port->required());
  const LoadError error =
      test::LoadErrorOf(factory_, test::MainTree(R"(<Delay name="d"><AlwaysSuccess/></Delay>)"));
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("missing required port 'delay_msec'"),
            std::string::npos)
      << error.what();
}

// ---- Sleep

TEST_F(TimingTest, SleepRunsForItsDurationOfMissionTime) {
  LoadMain(R"(<Sleep name="s" msec="250"/>)");
  // t (s) | root    | changes
  // 1.0   | RUNNING | s I->R
  // 1.125 | RUNNING |
  // 1.25  | SUCCESS | s R->S, s S->I
  EXPECT_EQ(Tick(1.0), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"s I->R"}));
  EXPECT_EQ(Tick(1.125), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), List{});
  EXPECT_EQ(Tick(1.25), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"s R->S", "s S->I"}));
}

TEST_F(TimingTest, SleepOfZeroSucceedsAtOnce) {
  LoadMain(R"(<Sleep name="s" msec="0"/>)");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(), (List{"s I->S", "s S->I"}));
}

TEST_F(TimingTest, SleepHaltedRestartsTheWait) {
  LoadMain(R"(<Sleep name="s" msec="250"/>)");
  // t (s) | root    | changes
  // 0.0   | RUNNING | s I->R
  // halt  |         | s R->I
  // 0.125 | RUNNING | s I->R
  // 0.25  | RUNNING |                (would have woken at 0.25 without the halt)
  // 0.375 | SUCCESS | s R->S, s S->I
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  tree_->Halt();
  EXPECT_EQ(Changes(), (List{"s I->R", "s R->I"}));
  EXPECT_EQ(Tick(0.125), NodeStatus::kRunning);
  EXPECT_EQ(Tick(0.25), NodeStatus::kRunning);
  EXPECT_EQ(Tick(0.375), NodeStatus::kSuccess);
}

TEST_F(TimingTest, SleepMsecIsARequiredUnsignedPort) {
  const PortInfo* port = test::PortOf(factory_, "Sleep", "msec");
  ASSERT_NE(port, nullptr);
  EXPECT_EQ(port->type, &TypeOf<unsigned>());
  EXPECT_TRUE(port->required());
  EXPECT_EQ(factory_.Find("Sleep")->kind, NodeKind::kAction);
}

// ---- The clock itself

TEST_F(TimingTest, MissionTimeMustBeFiniteAndNeverGoBackwards) {
  LoadMain(R"(<Sleep name="s" msec="250"/>)");
  EXPECT_EQ(Tick(2.0), NodeStatus::kRunning);
  EXPECT_THROW(tree_->TickOnce(1.0), std::invalid_argument);
  EXPECT_THROW(tree_->TickOnce(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(tree_->TickOnce(std::numeric_limits<double>::infinity()), std::invalid_argument);
  // The same time again is allowed, and the tree goes on.
  EXPECT_EQ(tree_->TickOnce(2.0), NodeStatus::kRunning);
  EXPECT_EQ(tree_->TickOnce(2.25), NodeStatus::kSuccess);
  EXPECT_DOUBLE_EQ(tree_->now_s(), 2.25);
}

TEST_F(TimingTest, TimeoutReadsItsLimitFromTheBlackboard) {
  LoadMain(
      R"(<Timeout name="to" msec="{limit_ms}"><TestAction name="a" script="RUNNING"/></Timeout>)");
  Board().Set("limit_ms", 500u);
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(0.25), NodeStatus::kRunning);
  EXPECT_EQ(Tick(0.5), NodeStatus::kFailure);
}

TEST_F(TimingTest, TimeoutOfZeroMeansNoLimit) {
  LoadMain(R"(<Timeout name="to" msec="0"><TestAction name="a" script="RUNNING"/></Timeout>)");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(1.0e6), NodeStatus::kRunning);
}

TEST_F(TimingTest, DelayOfZeroTicksTheChildAtOnce) {
  // A choice of the mission clock (bt/README.md): BT.CPP's timer thread would make the first
  // tick RUNNING; with the time carried by the tick, no time has to pass.
  LoadMain(R"(<Delay name="d" delay_msec="0"><AlwaysSuccess name="s"/></Delay>)");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
}

}  // namespace
}  // namespace talon::bt
