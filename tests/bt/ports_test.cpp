// Typed ports on a custom node type: int, double, bool, string, ';'-separated vectors and
// named enums, given as literals, defaults or {key} references; outputs; a custom stateful
// action's halt and a custom condition.
#include "bt/core/ports.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "bt/core/condition_node.hpp"
#include "bt/core/stateful_action_node.hpp"
#include "bt/core/sync_action_node.hpp"
#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

enum class Mode { kSearch, kApproach, kStrike };

}  // namespace

template <>
struct EnumNames<Mode> {
  static constexpr std::pair<std::string_view, Mode> kValues[] = {
      {"SEARCH", Mode::kSearch}, {"APPROACH", Mode::kApproach}, {"STRIKE", Mode::kStrike}};
};

namespace {

using test::List;
using test::TreeTest;

/// What the last Probe tick read from its ports.
struct ProbeReading {
  int count = 0;
  double speed_m_s = 0.0;
  bool armed = false;
  std::string label;
  std::vector<int> ids;
  Mode mode = Mode::kSearch;
};

/// A leaf that reads one port of each kind, and writes their sum to an output.
class Probe : public SyncActionNode {
 public:
  static constexpr std::string_view kDescription = "Reads every kind of port.";
  static PortList Ports() {
    return {InputPort<int>("count", "how many"),
            InputPort<double>("speed", "2.5", "cruise speed, m/s"),
            InputPort<bool>("armed", "false", "whether to strike"),
            InputPort<std::string>("label", "none", "a name"),
            InputPort<std::vector<int>>("ids", "", "balloon ids, ';'-separated"),
            InputPort<Mode>("mode", "SEARCH", "what to do"),
            OutputPort<int>("total", "count plus the ids"),
            OutputPort<std::string>("summary", "{summary}", "the label and mode")};
  }

  Probe(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config),
        count_(config, "count"),
        speed_(config, "speed"),
        armed_(config, "armed"),
        label_(config, "label"),
        ids_(config, "ids"),
        mode_(config, "mode"),
        total_(config, "total"),
        summary_(config, "summary") {}

  static inline ProbeReading last;

 private:
  NodeStatus OnTick() override {
    last = ProbeReading{count_.Get(), speed_.Get(), armed_.Get(),
                        label_.Get(), ids_.Get(),   mode_.Get()};
    int total = last.count;
    for (int id : last.ids)
      total += id;
    total_.Set(total);
    summary_.Set(last.label + ":" + TextConversion<Mode>::Format(last.mode));
    return NodeStatus::kSuccess;
  }

  Input<int> count_;
  Input<double> speed_;
  Input<bool> armed_;
  Input<std::string> label_;
  Input<std::vector<int>> ids_;
  Input<Mode> mode_;
  Output<int> total_;
  Output<std::string> summary_;
};

/// A stateful action that counts its hooks: runs `ticks` ticks, then succeeds.
class Approach : public StatefulActionNode {
 public:
  static PortList Ports() { return {InputPort<int>("ticks", "2", "ticks to run")}; }
  Approach(std::string name, const NodeConfig& config)
      : StatefulActionNode(std::move(name), config), ticks_(config, "ticks") {}

  static inline int started = 0;
  static inline int halted = 0;

 private:
  NodeStatus OnStart() override {
    ++started;
    left_ = ticks_.Get();
    return NodeStatus::kRunning;
  }
  NodeStatus OnRunning() override {
    return --left_ <= 0 ? NodeStatus::kSuccess : NodeStatus::kRunning;
  }
  void OnHalted() override { ++halted; }

  Input<int> ticks_;
  int left_ = 0;
};

/// A condition on a bool port.
class IsArmed : public ConditionNode {
 public:
  static PortList Ports() { return {InputPort<bool>("armed", "")}; }
  IsArmed(std::string name, const NodeConfig& config)
      : ConditionNode(std::move(name), config), armed_(config, "armed") {}

 private:
  bool Check() override { return armed_.Get(); }
  Input<bool> armed_;
};

class PortsTest : public TreeTest {
 protected:
  void SetUp() override {
    factory_.Register<Probe>("Probe");
    factory_.Register<Approach>("Approach");
    factory_.Register<IsArmed>("IsArmed");
    Probe::last = {};
    Approach::started = 0;
    Approach::halted = 0;
  }
};

TEST_F(PortsTest, ManifestListsEveryPortWithDirectionTypeAndDefault) {
  const NodeManifest* manifest = factory_.Find("Probe");
  ASSERT_NE(manifest, nullptr);
  EXPECT_EQ(manifest->kind, NodeKind::kAction);
  EXPECT_EQ(manifest->description, "Reads every kind of port.");
  ASSERT_EQ(manifest->ports.size(), 8u);
  const PortInfo* count = manifest->FindPort("count");
  EXPECT_TRUE(count->required());
  EXPECT_EQ(count->type_name, "int");
  EXPECT_EQ(manifest->FindPort("speed")->default_text, "2.5");
  EXPECT_EQ(manifest->FindPort("speed")->type_name, "double");
  EXPECT_FALSE(manifest->FindPort("speed")->required());
  EXPECT_EQ(manifest->FindPort("mode")->type, &TypeOf<Mode>());
  EXPECT_EQ(manifest->FindPort("total")->direction, PortDirection::kOutput);
  EXPECT_FALSE(manifest->FindPort("total")->required());
  EXPECT_EQ(manifest->FindPort("summary")->description, "the label and mode");
}

TEST_F(PortsTest, LiteralsConvertToEachPortType) {
  LoadMain(R"(<Probe name="p" count="3" speed="-1.5e1" armed="true" label="red one"
                  ids="1;2;3" mode="APPROACH" total="{total}"/>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Probe::last.count, 3);
  EXPECT_DOUBLE_EQ(Probe::last.speed_m_s, -15.0);
  EXPECT_TRUE(Probe::last.armed);
  EXPECT_EQ(Probe::last.label, "red one");
  EXPECT_EQ(Probe::last.ids, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(Probe::last.mode, Mode::kApproach);
  // and the outputs are typed entries.
  ASSERT_NE(Board().Find("total"), nullptr);
  ASSERT_NE(Board().Find("total")->value().TryGet<int>(), nullptr);
  EXPECT_EQ(Board().Get<int>("total"), 9);
  EXPECT_EQ(Board().Get<std::string>("summary"), "red one:APPROACH");
}

TEST_F(PortsTest, DefaultsApplyWhenAPortIsNotGiven) {
  LoadMain(R"(<Probe name="p" count="1"/>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_DOUBLE_EQ(Probe::last.speed_m_s, 2.5);
  EXPECT_FALSE(Probe::last.armed);
  EXPECT_EQ(Probe::last.label, "none");
  EXPECT_TRUE(Probe::last.ids.empty());
  EXPECT_EQ(Probe::last.mode, Mode::kSearch);
  // The unconnected output `total` is ignored; `summary` has a default key.
  EXPECT_EQ(Board().Find("total"), nullptr);
  EXPECT_EQ(Board().Get<std::string>("summary"), "none:SEARCH");
}

TEST_F(PortsTest, ReferencesReadTheCurrentBlackboardValueOnEveryTick) {
  LoadMain(R"(<Probe name="p" count="{n}" speed="{v}" armed="{armed}" label="{name}" ids="{ids}"
                  mode="{mode}"/>)");
  // tick | n | v   | armed | name | ids      | mode
  // 1    | 1 | 0.5 | false | a    | {4}      | STRIKE
  // 2    | 2 | 1.5 | true  | b    | {5, 6}   | SEARCH (given as its name)
  Board().Set("n", 1);
  Board().Set("v", 0.5);
  Board().Set("armed", false);
  Board().Set("name", std::string("a"));
  Board().Set("ids", std::vector<int>{4});
  Board().Set("mode", Mode::kStrike);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Probe::last.count, 1);
  EXPECT_EQ(Probe::last.ids, (std::vector<int>{4}));
  EXPECT_EQ(Probe::last.mode, Mode::kStrike);
  Board().Set("n", 2);
  Board().Set("v", 1.5);
  Board().Set("armed", true);
  Board().Set("name", std::string("b"));
  Board().Set("ids", std::vector<int>{5, 6});
  Board().Set("mode", std::string("SEARCH"));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Probe::last.count, 2);
  EXPECT_DOUBLE_EQ(Probe::last.speed_m_s, 1.5);
  EXPECT_TRUE(Probe::last.armed);
  EXPECT_EQ(Probe::last.label, "b");
  EXPECT_EQ(Probe::last.ids, (std::vector<int>{5, 6}));
  EXPECT_EQ(Probe::last.mode, Mode::kSearch);
}

TEST_F(PortsTest, ScriptValuesConvertToTypedPorts) {
  // Given script-written entries (an integer, a double, a string) read by typed ports,
  LoadMain(R"(<Sequence name="seq">
      <Script name="init" code="n := 4; v := n / 2; name := 'x' .. n; ids := '7;8'"/>
      <Probe name="p" count="{n}" speed="{v}" label="{name}" ids="{ids}" mode="2"/>
    </Sequence>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Probe::last.count, 4);
  EXPECT_DOUBLE_EQ(Probe::last.speed_m_s, 2.0);
  EXPECT_EQ(Probe::last.label, "x4");
  EXPECT_EQ(Probe::last.ids, (std::vector<int>{7, 8}));
  EXPECT_EQ(Probe::last.mode, Mode::kStrike);  // an enum given by its number
}

TEST_F(PortsTest, LiteralsThatDoNotConvertAreLoadErrorsAtTheAttribute) {
  struct Case {
    std::string attributes;
    std::string message;
    int column;  // of the attribute's name: `<Probe name="p" ` is 16 characters
  };
  const std::vector<Case> cases = {
      {R"(count="three")", "port 'count' of Probe expects int", 17},
      {R"(count="1" speed="fast")", "port 'speed' of Probe expects double", 27},
      {R"(count="1" armed="yes please")", "port 'armed' of Probe expects bool", 27},
      {R"(count="1" ids="1;x;3")", "port 'ids' of Probe expects vector", 27},
      {R"(count="1" mode="ATTACK")", "'ATTACK' is not one of SEARCH, APPROACH, STRIKE", 27},
      {R"(count="99999999999")", "out of range for int", 17},
  };
  for (const Case& c : cases) {
    const std::string xml = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n<Probe name=\"p\" " +
                            c.attributes + "/>\n</BehaviorTree></root>";
    const LoadError error = test::LoadErrorOf(factory_, xml);
    ASSERT_FALSE(error.diagnostics().empty()) << c.attributes;
    EXPECT_NE(error.diagnostics()[0].message.find(c.message), std::string::npos)
        << c.attributes << "\n"
        << error.what();
    EXPECT_EQ(error.diagnostics()[0].location.line, 2) << c.attributes;
    EXPECT_EQ(error.diagnostics()[0].location.column, c.column) << c.attributes;
  }
}

TEST_F(PortsTest, StatefulActionHaltCallsOnHaltedOnlyWhenRunning) {
  // Given a custom stateful action under a ReactiveSequence whose gate fails on tick 2,
  LoadMain(R"(<ReactiveSequence name="rs">
      <TestCondition name="gate" script="SUCCESS,FAILURE,SUCCESS"/>
      <Approach name="go" ticks="2"/>
    </ReactiveSequence>)");
  // tick | root    | changes                                        | started | halted
  // 1    | RUNNING | rs I->R, gate I->S, go I->R, gate S->I          | 1       | 0
  // 2    | FAILURE | gate I->F, gate F->I, go R->I, rs R->F, rs F->I | 1       | 1
  // 3    | RUNNING | rs I->R, gate I->S, go I->R, gate S->I          | 2       | 1
  // 4    | RUNNING | gate I->S, gate S->I                            | 2       | 1
  // 5    | SUCCESS | gate I->S, go R->S, gate S->I, go S->I, rs ...  | 2       | 1
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"rs I->R", "gate I->S", "go I->R", "gate S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"gate I->F", "gate F->I", "go R->I", "rs R->F", "rs F->I"}));
  EXPECT_EQ(Approach::started, 1);
  EXPECT_EQ(Approach::halted, 1);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Approach::started, 2);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Approach::started, 2);
  EXPECT_EQ(Approach::halted, 1);  // finishing is not halting
  tree_->Halt();
  EXPECT_EQ(Approach::halted, 1);  // nor is halting an IDLE tree
}

TEST_F(PortsTest, CustomConditionReadsItsPort) {
  LoadMain(R"(<IsArmed name="armed" armed="{armed}"/>)");
  Board().Set("armed", true);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  Board().Set("armed", false);
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(factory_.Find("IsArmed")->kind, NodeKind::kCondition);
  EXPECT_TRUE(test::PortOf(factory_, "IsArmed", "armed")->required());
}

TEST_F(PortsTest, TwoPortsOfDifferentTypesOnOneKeyAreALoadError) {
  // Given an int port and a double port sharing {k},
  const LoadError error = test::LoadErrorOf(factory_, R"(<root BTCPP_format="4">
<BehaviorTree ID="M">
  <Sequence>
    <Probe name="a" count="{k}"/>
    <Probe name="b" count="1" speed="{k}"/>
  </Sequence>
</BehaviorTree>
</root>)");
  // then the second is the clash, naming both ports.
  ASSERT_FALSE(error.diagnostics().empty());
  const Diagnostic& d = error.diagnostics()[0];
  EXPECT_EQ(d.message,
            "blackboard key 'k' is a double here (b: Probe.speed), but test.xml:4:21 reads it as "
            "int (a: Probe.count)");
  EXPECT_EQ(d.location.line, 5);
  EXPECT_EQ(d.location.column, 31);
  // A string port on the same key is no clash (strings read any value as text).
  LoadMain(R"(<Sequence name="s">
      <Probe name="a" count="{k}" total="{k}"/>
      <Probe name="b" count="1" label="{k}"/>
    </Sequence>)");
  Board().Set("k", 5);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Probe::last.label, "5");
}

TEST_F(PortsTest, OutputPortGivenALiteralIsALoadError) {
  const LoadError error =
      test::LoadErrorOf(factory_,
                        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n"
                        "  <Probe name=\"p\" count=\"1\" total=\"42\"/>\n</BehaviorTree></root>");
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find(
                "output port 'total' of Probe must name a blackboard key, like \"{total}\"; got "
                "\"42\""),
            std::string::npos)
      << error.what();
  EXPECT_EQ(error.diagnostics()[0].location.line, 2);
  EXPECT_EQ(error.diagnostics()[0].location.column, 29);
}

}  // namespace
}  // namespace talon::bt
