// AlwaysSuccess, AlwaysFailure, Script, ScriptCondition, SetBlackboard, UnsetBlackboard,
// TestAction and TestCondition.
#include <gtest/gtest.h>

#include <cstdint>

#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

class LeafTest : public TreeTest {};

TEST_F(LeafTest, AlwaysSuccessAndAlwaysFailureReturnTheirStatusAndHaveNoPorts) {
  LoadMain(R"(<Fallback name="fb"><AlwaysFailure name="f"/><AlwaysSuccess name="s"/></Fallback>)");
  // tick | root    | changes
  // 1    | SUCCESS | fb I->R, f I->F, s I->S, f F->I, s S->I, fb R->S, fb S->I
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Changes(),
            (List{"fb I->R", "f I->F", "s I->S", "f F->I", "s S->I", "fb R->S", "fb S->I"}));
  EXPECT_TRUE(factory_.Find("AlwaysSuccess")->ports.empty());
  EXPECT_TRUE(factory_.Find("AlwaysFailure")->ports.empty());
  EXPECT_EQ(factory_.Find("AlwaysFailure")->max_children, 0);
}

TEST_F(LeafTest, HaltingSynchronousLeavesOnlyResetsThem) {
  // Given every synchronous leaf type finished before a running action,
  LoadMain(R"(<Sequence name="seq">
      <Script name="sc" code="x := 1"/>
      <ScriptCondition name="cond" code="x == 1"/>
      <SetBlackboard name="set" value="7" output_key="y"/>
      <UnsetBlackboard name="unset" key="y"/>
      <AlwaysSuccess name="s"/>
      <ForceSuccess name="fs"><AlwaysFailure name="f"/></ForceSuccess>
      <TestCondition name="tc" script="SUCCESS"/>
      <TestAction name="a" script="RUNNING"/>
    </Sequence>)");
  // tick | root    | changes
  // 1    | RUNNING | seq I->R, sc I->S, cond I->S, set I->S, unset I->S, s I->S, fs I->R,
  //      |         | f I->F, f F->I, fs R->S, tc I->S, a I->R
  const List run = {"seq I->R", "sc I->S", "cond I->S", "set I->S", "unset I->S", "s I->S",
                    "fs I->R",  "f I->F",  "f F->I",    "fs R->S",  "tc I->S",    "a I->R"};
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), run);
  // when the tree is halted, then each is reset to IDLE in order, and only `a` was RUNNING:
  // halt | sc S->I, cond S->I, set S->I, unset S->I, s S->I, fs S->I, tc S->I, a R->I, seq R->I
  tree_->Halt();
  EXPECT_EQ(Changes(), (List{"sc S->I", "cond S->I", "set S->I", "unset S->I", "s S->I", "fs S->I",
                             "tc S->I", "a R->I", "seq R->I"}));
  // and the next run does them all again, in the same order.
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), run);
}

TEST_F(LeafTest, ScriptWritesTheBlackboardWithBehaviorTreeCppNumberKinds) {
  // Given a Script creating an integer, a real and a string,
  LoadMain(R"(<Script name="sc" code="i := 7; d := i / 2; s := 'n=' .. i; i += 1"/>)");
  // when ticked, then it succeeds; an integer literal makes an integer entry, arithmetic a
  // double, and assigning back into an integer keeps it integral (conformance item 10):
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Board().Find("i")->value().kind(), ValueKind::kInteger);
  EXPECT_EQ(Board().Get<std::int64_t>("i"), 8);
  EXPECT_EQ(Board().Find("d")->value().kind(), ValueKind::kReal);
  EXPECT_EQ(Board().Get<double>("d"), 3.5);
  EXPECT_EQ(Board().Get<std::string>("s"), "n=7");
}

TEST_F(LeafTest, ScriptCodeIsARequiredStringPort) {
  const PortInfo* port = test::PortOf(factory_, "Script", "code");
  ASSERT_NE(port, nullptr);
  EXPECT_TRUE(port->required());
  EXPECT_EQ(port->type, &TypeOf<std::string>());
  const LoadError error = test::LoadErrorOf(factory_, test::MainTree(R"(<Script name="sc"/>)"));
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("missing required port 'code' on Script 'sc'"),
            std::string::npos)
      << error.what();
}

TEST_F(LeafTest, ScriptConditionSucceedsWhenTheExpressionHolds) {
  LoadMain(R"(<Sequence name="seq">
      <Script name="bump" code="n := n + 1"/>
      <ScriptCondition name="cond" code="!(n == 5) &amp;&amp; n &lt;= 2"/>
    </Sequence>)");
  // n | root
  // 1 | SUCCESS
  // 2 | SUCCESS
  // 3 | FAILURE
  Board().Set("n", 0);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_FALSE(tree_->last_error().has_value());
  const PortInfo* port = test::PortOf(factory_, "ScriptCondition", "code");
  ASSERT_NE(port, nullptr);
  EXPECT_TRUE(port->required());
  EXPECT_EQ(factory_.Find("ScriptCondition")->kind, NodeKind::kCondition);
}

TEST_F(LeafTest, SetBlackboardWritesALiteralAndCopiesAnEntry) {
  LoadMain(R"(<Sequence name="seq">
      <SetBlackboard name="lit" value="hello" output_key="greeting"/>
      <SetBlackboard name="copy" value="{greeting}" output_key="{echo}"/>
    </Sequence>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Board().Get<std::string>("greeting"), "hello");
  EXPECT_EQ(Board().Get<std::string>("echo"), "hello");
}

TEST_F(LeafTest, SetBlackboardConvertsTextToTheTypeOfTheDestination) {
  // Given a key declared int by Repeat's num_cycles port,
  LoadMain(R"(<Sequence name="seq">
      <SetBlackboard name="set" value="2" output_key="n"/>
      <Repeat name="rep" num_cycles="{n}"><AlwaysSuccess name="s"/></Repeat>
    </Sequence>)");
  // when SetBlackboard writes "2" there, then the entry holds the int 2.
  Tick();
  ASSERT_NE(Board().Find("n"), nullptr);
  EXPECT_NE(Board().Find("n")->value().TryGet<int>(), nullptr)
      << Board().Find("n")->value().ToText();
  EXPECT_EQ(Board().Get<int>("n"), 2);
}

TEST_F(LeafTest, SetBlackboardFailsWhenTheCopiedEntryWasNeverWritten) {
  LoadMain(R"(<SetBlackboard name="copy" value="{nothing}" output_key="dst"/>)");
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_FALSE(Board().Get<std::string>("dst").has_value());
  // The ports: value (any type, required) and output_key (in/out, required).
  const PortInfo* value = test::PortOf(factory_, "SetBlackboard", "value");
  const PortInfo* key = test::PortOf(factory_, "SetBlackboard", "output_key");
  ASSERT_TRUE(value && key);
  EXPECT_TRUE(value->required());
  EXPECT_EQ(key->direction, PortDirection::kInOut);
}

TEST_F(LeafTest, UnsetBlackboardEmptiesTheEntry) {
  LoadMain(R"(<Sequence name="seq">
      <Script name="set" code="x := 5"/>
      <UnsetBlackboard name="unset" key="x"/>
    </Sequence>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  const Entry* entry = Board().Find("x");
  EXPECT_TRUE(entry == nullptr || !entry->has_value());
  const PortInfo* port = test::PortOf(factory_, "UnsetBlackboard", "key");
  ASSERT_NE(port, nullptr);
  EXPECT_TRUE(port->required());
}

TEST_F(LeafTest, TestActionStepsThroughItsScriptAndRepeatsTheLastEntry) {
  LoadMain(R"(<TestAction name="a" script="RUNNING,FAILURE,SUCCESS"/>)");
  // tick | root
  // 1    | RUNNING
  // 2    | FAILURE
  // 3    | SUCCESS
  // 4    | SUCCESS   (the last entry repeats; finishing does not rewind)
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
}

TEST_F(LeafTest, TestActionHaltRewindsTheScript) {
  LoadMain(R"(<TestAction name="a" script="RUNNING,FAILURE"/>)");
  // tick | root    | changes
  // 1    | RUNNING | a I->R
  // halt |         | a R->I
  // 2    | RUNNING | a I->R      (entry 1 again, not FAILURE)
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  tree_->Halt();
  EXPECT_EQ(Changes(), (List{"a I->R", "a R->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
}

TEST_F(LeafTest, TestConditionNeverRewinds) {
  // Given a TestCondition reset by a ReactiveSequence every tick and by a halt of the tree,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="c" script="SUCCESS,SUCCESS,FAILURE"/>
      <TestAction name="a" script="RUNNING"/>
    </ReactiveSequence>)");
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  tree_->Halt();
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  // then its third tick still gets its third entry.
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
}

TEST_F(LeafTest, TestLeafScriptsAreCheckedWhileLoading) {
  // Given the script port of both test leaves (string, default SUCCESS),
  for (const char* type : {"TestAction", "TestCondition"}) {
    const PortInfo* port = test::PortOf(factory_, type, "script");
    ASSERT_NE(port, nullptr);
    EXPECT_EQ(port->default_text, "SUCCESS") << type;
  }
  // then an unknown status is a load error pointing at the entry,
  const LoadError typo = test::LoadErrorOf(factory_,
                                           "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n"
                                           "<TestAction name=\"a\" script=\"RUNNING,SUCESS\"/>\n"
                                           "</BehaviorTree></root>");
  ASSERT_FALSE(typo.diagnostics().empty());
  EXPECT_NE(typo.diagnostics()[0].message.find("SUCESS"), std::string::npos) << typo.what();
  EXPECT_EQ(typo.diagnostics()[0].location.line, 2);
  EXPECT_EQ(typo.diagnostics()[0].location.column, 38);  // the S of SUCESS
  // and a TestCondition may not return RUNNING.
  const LoadError running = test::LoadErrorOf(
      factory_, test::MainTree(R"(<TestCondition name="c" script="SUCCESS,RUNNING"/>)"));
  ASSERT_FALSE(running.diagnostics().empty());
  EXPECT_NE(running.diagnostics()[0].message.find("RUNNING"), std::string::npos) << running.what();
}

TEST_F(LeafTest, ReadingAnUnsetEntryIsAFaultOfTheReader) {
  LoadMain(R"(<Sequence name="seq">
      <Script name="set" code="x := 1"/>
      <UnsetBlackboard name="unset" key="x"/>
      <ScriptCondition name="check" code="x == 1"/>
    </Sequence>)");
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  ASSERT_TRUE(tree_->last_error().has_value());
  EXPECT_EQ(tree_->last_error()->path, "check");
}

}  // namespace
}  // namespace talon::bt
