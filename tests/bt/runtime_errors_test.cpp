// Run-time faults: the tick returns FAILURE, Tree::last_error() names the node (path, uid,
// type), whatever was RUNNING is halted, observers hear of it, and a later tick works again.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "bt/core/action_node.hpp"
#include "bt/core/sync_action_node.hpp"
#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

/// A synchronous leaf that wrongly returns RUNNING while `misbehave` is set.
class Hasty : public SyncActionNode {
 public:
  Hasty(std::string name, const NodeConfig& config) : SyncActionNode(std::move(name), config) {}
  static inline bool misbehave = true;

 private:
  NodeStatus OnTick() override { return misbehave ? NodeStatus::kRunning : NodeStatus::kSuccess; }
};

/// A leaf whose implementation throws a plain exception.
class Thrower : public SyncActionNode {
 public:
  Thrower(std::string name, const NodeConfig& config) : SyncActionNode(std::move(name), config) {}

 private:
  NodeStatus OnTick() override { throw std::runtime_error("gimbal driver gone"); }
};

/// A leaf that implements Tick itself and wrongly returns IDLE.
class Idler : public ActionNode {
 public:
  Idler(std::string name, const NodeConfig& config) : ActionNode(std::move(name), config) {}

 private:
  NodeStatus Tick() override { return NodeStatus::kIdle; }
};

class ErrorRecorder : public TreeObserver {
 public:
  void OnStatusChange(const TreeNode&, NodeStatus, NodeStatus, double) override {}
  void OnError(const TickError& error, double time_s) override {
    errors.push_back(error);
    times.push_back(time_s);
  }
  std::vector<TickError> errors;
  std::vector<double> times;
};

class RuntimeErrorsTest : public TreeTest {
 protected:
  void SetUp() override {
    factory_.Register<Hasty>("Hasty");
    factory_.Register<Thrower>("Thrower");
    factory_.Register<Idler>("Idler");
    Hasty::misbehave = true;
  }

  // Loads `faulty` as the second child of a Parallel whose first child keeps RUNNING, so
  // the fault happens while another node runs:
  //   uid 1 par (Parallel), uid 2 busy (TestAction RUNNING), uid 3 seq (Sequence),
  //   uid 4 wait (TestAction RUNNING,SUCCESS), uid 5 the faulty node.
  void LoadWithBusySibling(const std::string& faulty) {
    Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel name="par">
      <TestAction name="busy" script="RUNNING"/>
      <Sequence name="seq">
        <TestAction name="wait" script="RUNNING,SUCCESS"/>
        )" +
         faulty + R"(
      </Sequence>
    </Parallel>
  </BehaviorTree>
</root>)");
    tree_->AddObserver(errors_);
  }

  // Ticks twice (the fault is on tick 2, at t = 2) and checks the clean stop.
  void ExpectCleanStop(const std::string& type, const std::string& message_part) {
    EXPECT_EQ(Tick(1.0), NodeStatus::kRunning);
    Changes();
    // tick | root    | changes
    // 2    | FAILURE | wait R->S, (fault in uid 5), then the halt: busy R->I, wait S->I,
    //      |         | seq R->I, par R->I
    EXPECT_EQ(Tick(2.0), NodeStatus::kFailure);
    const List changes = Changes();
    EXPECT_NE(std::find(changes.begin(), changes.end(), "busy R->I"), changes.end())
        << ::testing::PrintToString(changes);
    EXPECT_EQ(changes.back(), "par R->I") << ::testing::PrintToString(changes);
    for (const auto& node : tree_->nodes()) {
      EXPECT_EQ(node->status(), NodeStatus::kIdle) << node->path();
    }
    ASSERT_TRUE(tree_->last_error().has_value());
    const TickError& error = *tree_->last_error();
    EXPECT_EQ(error.uid, 5);
    EXPECT_EQ(error.path, "fault");
    EXPECT_EQ(error.registration_id, type);
    EXPECT_NE(error.message.find(message_part), std::string::npos) << error.message;
    EXPECT_NE(error.ToString().find("node 'fault' (" + type + ", uid 5)"), std::string::npos)
        << error.ToString();
    ASSERT_EQ(errors_.errors.size(), 1u);
    EXPECT_EQ(errors_.errors[0].uid, 5);
    EXPECT_EQ(errors_.times[0], 2.0);
  }

  ErrorRecorder errors_;
};

TEST_F(RuntimeErrorsTest, ReadingAKeyNeverWrittenStopsTheTreeCleanly) {
  LoadWithBusySibling(R"(<Sleep name="fault" msec="{nap_ms}"/>)");
  ExpectCleanStop("Sleep", "nap_ms");
  // When the key is written, the next tick works again from a fresh start.
  Board().Set("nap_ms", 500u);
  EXPECT_EQ(Tick(3.0), NodeStatus::kRunning);
  EXPECT_EQ(Node("busy").status(), NodeStatus::kRunning);
}

TEST_F(RuntimeErrorsTest, ScriptReadingAnUnknownVariableStopsTheTreeCleanly) {
  LoadWithBusySibling(R"(<Script name="fault" code="y := altitude + 1"/>)");
  ExpectCleanStop("Script", "altitude");
  Board().Set("altitude", 10.0);
  EXPECT_EQ(Tick(3.0), NodeStatus::kRunning);
}

TEST_F(RuntimeErrorsTest, ScriptConditionReadingAnUnknownVariableStopsTheTreeCleanly) {
  LoadWithBusySibling(R"(<ScriptCondition name="fault" code="battery &gt; 20"/>)");
  ExpectCleanStop("ScriptCondition", "battery");
}

TEST_F(RuntimeErrorsTest, PreConditionReadingAnUnknownVariableNamesItsNode) {
  LoadWithBusySibling(R"(<AlwaysSuccess name="fault" _skipIf="skip_it"/>)");
  ExpectCleanStop("AlwaysSuccess", "skip_it");
}

TEST_F(RuntimeErrorsTest, SynchronousNodeReturningRunningStopsTheTreeCleanly) {
  LoadWithBusySibling(R"(<Hasty name="fault"/>)");
  ExpectCleanStop("Hasty", "RUNNING");
  Hasty::misbehave = false;
  EXPECT_EQ(Tick(3.0), NodeStatus::kRunning);
}

TEST_F(RuntimeErrorsTest, ExceptionFromANodeStopsTheTreeCleanly) {
  LoadWithBusySibling(R"(<Thrower name="fault"/>)");
  ExpectCleanStop("Thrower", "gimbal driver gone");
}

TEST_F(RuntimeErrorsTest, FaultInsideASubTreeNamesTheFullPath) {
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="Work" name="work"/>
  </BehaviorTree>
  <BehaviorTree ID="Work">
    <Sequence name="body">
      <Script name="calc" code="out := missing * 2"/>
    </Sequence>
  </BehaviorTree>
</root>)");
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  ASSERT_TRUE(tree_->last_error().has_value());
  EXPECT_EQ(tree_->last_error()->path, "work/calc");
  EXPECT_EQ(tree_->last_error()->uid, 3);
  EXPECT_NE(tree_->last_error()->message.find("missing"), std::string::npos);
}

TEST_F(RuntimeErrorsTest, FaultInAnOnHaltedScriptDuringTheCleanStopStillLeavesTheTreeIdle) {
  // Given a running node whose _onHalted script reads a variable never written, and a
  // sibling that faults,
  Load(R"(<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Parallel name="par">
      <TestAction name="busy" script="RUNNING" _onHalted="z := never_written"/>
      <Sequence name="seq">
        <TestAction name="wait" script="RUNNING,SUCCESS"/>
        <Script name="fault" code="y := nope"/>
      </Sequence>
    </Parallel>
  </BehaviorTree>
</root>)");
  EXPECT_EQ(Tick(1.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(2.0), NodeStatus::kFailure);
  // then the first fault is the one reported, and every node is IDLE.
  ASSERT_TRUE(tree_->last_error().has_value());
  EXPECT_EQ(tree_->last_error()->path, "fault");
  for (const auto& node : tree_->nodes()) {
    EXPECT_EQ(node->status(), NodeStatus::kIdle) << node->path();
  }
  Board().Set("nope", 1);
  EXPECT_EQ(Tick(3.0), NodeStatus::kRunning);
}

TEST_F(RuntimeErrorsTest, ScriptWritingTheWrongTypeIntoATypedEntryNamesTheScript) {
  // Given {n} declared int by Repeat's num_cycles, and a script that stores a string there,
  LoadMain(R"(<Sequence name="seq">
      <Script name="sc" code="n := 'abc'"/>
      <Repeat name="r" num_cycles="{n}"><AlwaysSuccess/></Repeat>
    </Sequence>)");
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  ASSERT_TRUE(tree_->last_error().has_value());
  EXPECT_EQ(tree_->last_error()->path, "sc") << tree_->last_error()->ToString();
}

TEST_F(RuntimeErrorsTest, NodeReturningIdleIsAFaultOfThatNode) {
  // Given a leaf returning IDLE (which no node may return), alone or under various parents,
  for (const std::string parent :
       {"", "Sequence", "ForceSuccess", "ForceFailure", "RunOnce", "Precondition if=\"true\"",
        "Timeout msec=\"10\"", "Delay delay_msec=\"0\"", "IfThenElse", "WhileDoElse"}) {
    SCOPED_TRACE(parent);
    const std::string type = parent.substr(0, parent.find(' '));
    const std::string second =
        (type == "IfThenElse" || type == "WhileDoElse") ? "<AlwaysSuccess/>" : "";
    LoadMain(parent.empty() ? R"(<Idler name="x"/>)"
                            : "<" + parent + R"(><Idler name="x"/>)" + second + "</" + type + ">");
    // when ticked, then the tick fails and the fault is the leaf's (BT.CPP: setStatus(IDLE)
    // throws inside the leaf's executeTick).
    EXPECT_EQ(Tick(), NodeStatus::kFailure);
    ASSERT_TRUE(tree_->last_error().has_value());
    EXPECT_EQ(tree_->last_error()->path, "x") << tree_->last_error()->ToString();
    EXPECT_EQ(tree_->last_error()->registration_id, "Idler");
    EXPECT_NE(tree_->last_error()->message.find("IDLE"), std::string::npos);
  }
}

TEST_F(RuntimeErrorsTest, FaultInAnOnHaltedScriptOfAReactiveHaltNamesThatNode) {
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="gate" script="SUCCESS,FAILURE"/>
      <TestAction name="a" script="RUNNING" _onHalted="x := nope"/>
    </ReactiveSequence>)");
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  ASSERT_TRUE(tree_->last_error().has_value());
  EXPECT_EQ(tree_->last_error()->path, "a");
  for (const auto& node : tree_->nodes()) {
    EXPECT_EQ(node->status(), NodeStatus::kIdle) << node->path();
  }
}

TEST_F(RuntimeErrorsTest, FaultInTheRootsPostConditionLeavesTheTreeIdle) {
  LoadMain(R"(<Sequence name="seq" _post="x := nope"><AlwaysSuccess name="s"/></Sequence>)");
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  ASSERT_TRUE(tree_->last_error().has_value());
  EXPECT_EQ(tree_->last_error()->path, "seq");
  for (const auto& node : tree_->nodes()) {
    EXPECT_EQ(node->status(), NodeStatus::kIdle) << node->path();
  }
}

TEST_F(RuntimeErrorsTest, ValuesThatDoNotFitTheTypedEntryAreFaults) {
  // Given {nap} declared unsigned by Sleep's msec port,
  LoadMain(R"(<Sequence name="seq">
      <Script name="set" code="nap := 0 - 5"/>
      <Sleep name="nap_node" msec="{nap}"/>
    </Sequence>)");
  // when a script stores -5 there, then the script is the culprit (the entry stays unsigned),
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  ASSERT_TRUE(tree_->last_error().has_value());
  EXPECT_EQ(tree_->last_error()->path, "set") << tree_->last_error()->ToString();
  // and when C++ code stores text that is no number, the reader is.
  LoadMain(R"(<Sleep name="nap_node" msec="{nap}"/>)");
  Board().Set("nap", std::string("soon"));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  ASSERT_TRUE(tree_->last_error().has_value());
  EXPECT_EQ(tree_->last_error()->path, "nap_node");
  EXPECT_NE(tree_->last_error()->message.find("msec"), std::string::npos)
      << tree_->last_error()->message;
}

}  // namespace
}  // namespace talon::bt
