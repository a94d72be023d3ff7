// Port constraints (bt/core/port_constraint.cpp): a literal the constraint rejects is a load
// error at its attribute, naming the node, the port, the value and the constraint; a `{key}`
// is left to the read, which fails the tick with the same words; a default that breaks its
// own constraint cannot be registered.
#include <gtest/gtest.h>

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bt/core/ports.hpp"
#include "bt/core/sync_action_node.hpp"
#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

/// One port per kind of constraint; reads them all on every tick.
class Probe : public SyncActionNode {
 public:
  static PortList Ports() {
    return {InputPort<double>("speed_m_s", "2.0", "positive").Positive(),
            InputPort<int>("count", "3", "at least 1").AtLeast(1),
            InputPort<double>("ratio", "0.5", "strictly between 0 and 1").Above(0.0).Below(1.0),
            InputPort<double>("limit_deg", "90", "at most 180").AtMost(180.0),
            InputPort<std::string>("mode", "lanes", "enum-like").OneOf({"lanes", "spiral"})};
  }
  Probe(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config),
        speed_m_s_(config, "speed_m_s"),
        count_(config, "count"),
        ratio_(config, "ratio"),
        limit_deg_(config, "limit_deg"),
        mode_(config, "mode") {}

 private:
  NodeStatus OnTick() override {
    speed_m_s_.Get();
    count_.Get();
    ratio_.Get();
    limit_deg_.Get();
    mode_.Get();
    return NodeStatus::kSuccess;
  }

  Input<double> speed_m_s_;
  Input<int> count_;
  Input<double> ratio_;
  Input<double> limit_deg_;
  Input<std::string> mode_;
};

struct LiteralCase {
  const char* port;
  const char* value;
  /// Empty: the literal loads.
  const char* rejection;
};

void PrintTo(const LiteralCase& row, std::ostream* out) {
  *out << row.port << "=\"" << row.value << "\"";
}

// One row per constraint kind: below, at and above each bound.
const LiteralCase kLiteralCases[] = {
    {"speed_m_s", "-2", "must be > 0, got -2"},
    {"speed_m_s", "0", "must be > 0, got 0"},
    {"speed_m_s", "0.001", ""},
    {"speed_m_s", "inf", "must be a finite number > 0, got inf"},
    {"speed_m_s", "nan", "must be a finite number > 0, got nan"},
    {"count", "0", "must be >= 1, got 0"},
    {"count", "1", ""},
    {"ratio", "0", "must be > 0 and < 1, got 0"},
    {"ratio", "0.999", ""},
    {"ratio", "1", "must be > 0 and < 1, got 1"},
    {"limit_deg", "180", ""},
    {"limit_deg", "180.5", "must be <= 180, got 180.5"},
    {"mode", "spiral", ""},
    {"mode", "zigzag", "must be one of 'lanes', 'spiral', got 'zigzag'"},
    {"mode", "spirl", "must be one of 'lanes', 'spiral', got 'spirl'; did you mean 'spiral'?"},
    // Compared exactly: the case matters.
    {"mode", "Lanes", "must be one of 'lanes', 'spiral', got 'Lanes'; did you mean 'lanes'?"},
    // A reference is not a literal: it is checked when read.
    {"speed_m_s", "{speed}", ""},
    {"mode", "{=}", ""},
};

class PortConstraintTest : public ::testing::TestWithParam<LiteralCase> {
 protected:
  void SetUp() override { factory_.Register<Probe>("Probe"); }
  NodeFactory factory_;
};

TEST_P(PortConstraintTest, LiteralIsCheckedWhileLoadingAtItsAttribute) {
  const LiteralCase& row = GetParam();
  // Given a tree giving one port a literal (the attribute starts at line 3, column 21),
  const std::string xml =
      test::MainTree("<Probe name=\"probe\" " + std::string(row.port) + "=\"" + row.value + "\"/>");
  if (std::string(row.rejection).empty()) {
    // then an admitted value (or a reference) loads,
    EXPECT_NO_THROW(TreeLoader(factory_).LoadText(xml, {}, "test.xml"));
    return;
  }
  // or else loading fails with one problem naming node, port, value and constraint, at the
  // attribute, in the compiler's file:line:col form.
  const LoadError error = test::LoadErrorOf(factory_, xml);
  ASSERT_EQ(error.diagnostics().size(), 1u) << error.what();
  const Diagnostic& problem = error.diagnostics()[0];
  EXPECT_EQ(problem.message,
            "port '" + std::string(row.port) + "' of Probe 'probe' " + row.rejection);
  EXPECT_EQ(problem.location.ToString(), "test.xml:3:21");
  EXPECT_NE(std::string(error.what()).find("test.xml:3:21: error: port '"), std::string::npos)
      << error.what();
}

// Names from the row and port: stable across runs, which ctest's test discovery needs.
template <typename Case>
std::string RowName(const ::testing::TestParamInfo<Case>& info) {
  return "Row" + std::to_string(info.index) + "_" + info.param.port;
}

INSTANTIATE_TEST_SUITE_P(EveryKind, PortConstraintTest, ::testing::ValuesIn(kLiteralCases),
                         RowName<LiteralCase>);

struct BlackboardCase {
  const char* port;
  Value value;
  /// Empty: the tick succeeds.
  const char* rejection;
};

void PrintTo(const BlackboardCase& row, std::ostream* out) {
  *out << row.port << " <- " << row.value.ToText();
}

class PortConstraintReadTest : public ::testing::TestWithParam<BlackboardCase> {
 protected:
  void SetUp() override { factory_.Register<Probe>("Probe"); }
  NodeFactory factory_;
};

TEST_P(PortConstraintReadTest, BlackboardValueIsCheckedWhenRead) {
  const BlackboardCase& row = GetParam();
  // Given a tree that feeds one port from the blackboard,
  Tree tree = TreeLoader(factory_).LoadText(
      test::MainTree("<Probe name=\"probe\" " + std::string(row.port) + "=\"{fed}\"/>"));
  tree.root_blackboard().Resolve("fed").SetValue(row.value);
  // when ticked,
  const NodeStatus status = tree.TickOnce(0.0);
  if (std::string(row.rejection).empty()) {
    EXPECT_EQ(status, NodeStatus::kSuccess);
    EXPECT_FALSE(tree.last_error().has_value());
    return;
  }
  // then a rejected value fails the tick, with the load check's words and the key's name.
  EXPECT_EQ(status, NodeStatus::kFailure);
  ASSERT_TRUE(tree.last_error().has_value());
  EXPECT_EQ(tree.last_error()->message, "cannot read input port '" + std::string(row.port) +
                                            "' from blackboard key 'fed': " + row.rejection);
}

INSTANTIATE_TEST_SUITE_P(
    EveryKind, PortConstraintReadTest,
    ::testing::Values(BlackboardCase{"speed_m_s", Value(-2.0), "must be > 0, got -2"},
                      BlackboardCase{"speed_m_s", Value(2.5), ""},
                      // An integer entry read by a double port: converted, then checked.
                      BlackboardCase{"speed_m_s", Value(std::int64_t{0}), "must be > 0, got 0"},
                      BlackboardCase{"count", Value(0), "must be >= 1, got 0"},
                      BlackboardCase{"count", Value(1), ""},
                      BlackboardCase{"limit_deg", Value(181.0), "must be <= 180, got 181"},
                      BlackboardCase{"mode", Value(std::string("zigzag")),
                                     "must be one of 'lanes', 'spiral', got 'zigzag'"},
                      BlackboardCase{"mode", Value(std::string("spiral")), ""}),
    RowName<BlackboardCase>);

class BadDefault : public SyncActionNode {
 public:
  static PortList Ports() {
    return {InputPort<double>("timeout_s", "0", "a default its constraint rejects").Positive()};
  }
  using SyncActionNode::SyncActionNode;

 private:
  NodeStatus OnTick() override { return NodeStatus::kSuccess; }
};

TEST(PortConstraint, ADefaultBreakingItsOwnConstraintCannotBeRegistered) {
  NodeFactory factory;
  try {
    factory.Register<BadDefault>("BadDefault");
    ADD_FAILURE() << "registered";
  } catch (const std::logic_error& error) {
    EXPECT_EQ(std::string(error.what()),
              "node type 'BadDefault', port 'timeout_s': default must be > 0, got 0");
  }
}

TEST(PortConstraint, EveryBuiltinDefaultSatisfiesItsConstraint) {
  const NodeFactory factory;
  for (const NodeManifest* manifest : factory.Manifests()) {
    for (const PortInfo& port : manifest->ports) {
      EXPECT_EQ(DefaultViolation(port), "") << manifest->registration_id << "." << port.name;
    }
  }
}

TEST(PortConstraint, ABoundOnATextPortOrAnyConstraintOnAnOutputIsAProgrammingError) {
  EXPECT_THROW(InputPort<std::string>("mode", "lanes", "text").AtLeast(1.0), std::logic_error);
  EXPECT_THROW(OutputPort<int>("target", "written").Positive(), std::logic_error);
  EXPECT_THROW(OutputPort<std::string>("area", "written").OneOf({"a"}), std::logic_error);
  EXPECT_NO_THROW(InOutPort<int>("counter", "0", "read and written").NonNegative());
}

TEST(PortConstraint, TextFormReadsBack) {
  // Given each constraint's text, as palettes and `talon nodes` show it,
  const std::vector<PortConstraint> constraints = {
      InputPort<double>("a", "x").Positive().constraint,
      InputPort<int>("b", "x").AtLeast(1).AtMost(10).constraint,
      InputPort<double>("c", "x").Above(-0.5).Below(2.25).constraint,
      InputPort<std::string>("d", "x").OneOf({"lanes", "spiral and back"}).constraint,
  };
  const std::vector<std::string> texts = {"> 0", ">= 1 and <= 10", "> -0.5 and < 2.25",
                                          "one of 'lanes', 'spiral and back'"};
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    EXPECT_EQ(constraints[i].ToString(), texts[i]);
    // when parsed back, then the same constraint results.
    PortConstraint parsed;
    std::string error;
    ASSERT_TRUE(PortConstraint::Parse(texts[i], parsed, error)) << texts[i] << ": " << error;
    EXPECT_EQ(parsed.ToString(), texts[i]);
  }
  PortConstraint ignored;
  std::string error;
  EXPECT_FALSE(PortConstraint::Parse("=> 3", ignored, error));
  EXPECT_FALSE(PortConstraint::Parse("> three", ignored, error));
  EXPECT_FALSE(PortConstraint::Parse("one of lanes", ignored, error));
}

}  // namespace
}  // namespace talon::bt
