// The load-time check that the ports naming one blackboard key agree on its type
// (bt/xml/blackboard_type_check.cpp): a row per kind of clash, with the whole message and the
// line and column it must point at, and a row per tree that must load, so that a check that
// rejects everything fails too.
#include "bt/xml/blackboard_type_check.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

#include "bt/core/ports.hpp"
#include "bt/core/sync_action_node.hpp"
#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

struct Pose3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

}  // namespace

template <>
struct TextConversion<Pose3> {
  static constexpr std::string_view kName = "Pose3";
};

namespace {

/// A leaf that only declares ports: the check never ticks.
template <typename Declared>
class PortsOnly : public SyncActionNode {
 public:
  static PortList Ports() { return Declared::Ports(); }
  PortsOnly(std::string name, const NodeConfig& config) : SyncActionNode(std::move(name), config) {}

 private:
  NodeStatus OnTick() override { return NodeStatus::kSuccess; }
};

struct DetectPorts {
  static PortList Ports() { return {OutputPort<double>("range_m", "range to the target")}; }
};
struct MoveToPorts {
  static PortList Ports() { return {InputPort<Pose3>("goal", "where to go")}; }
};
struct PlanPosePorts {
  static PortList Ports() { return {OutputPort<Pose3>("pose", "the planned pose")}; }
};
struct TrackPorts {
  static PortList Ports() { return {OutputPort<Pose3>("p_WT", "{p_WT}", "the target")}; }
};
struct WaitPorts {
  static PortList Ports() { return {InputPort<double>("range_m", "range to wait for")}; }
};
struct CountPorts {
  static PortList Ports() { return {InputPort<int>("n", "how many")}; }
};
struct SayPorts {
  static PortList Ports() { return {InputPort<std::string>("text", "what to say")}; }
};
struct LabelPorts {
  static PortList Ports() { return {OutputPort<std::string>("text", "a label")}; }
};

NodeFactory MakeFactory() {
  NodeFactory factory;
  factory.Register<PortsOnly<CountPorts>>("Count");
  factory.Register<PortsOnly<DetectPorts>>("Detect");
  factory.Register<PortsOnly<LabelPorts>>("Label");
  factory.Register<PortsOnly<MoveToPorts>>("MoveTo");
  factory.Register<PortsOnly<PlanPosePorts>>("PlanPose");
  factory.Register<PortsOnly<SayPorts>>("Say");
  factory.Register<PortsOnly<TrackPorts>>("Track");
  factory.Register<PortsOnly<WaitPorts>>("Wait");
  return factory;
}

/// `<root>` with a main tree whose Sequence holds `body` from line 4, then `more` (other
/// trees, a TreeNodesModel) from the line after `</BehaviorTree>`.
std::string Tree(const std::string& body, const std::string& more = "") {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
         "<BehaviorTree ID=\"Main\">\n"
         "  <Sequence>\n" +
         body + "\n  </Sequence>\n</BehaviorTree>\n" + more + "</root>\n";
}

struct ClashRow {
  const char* name;
  std::string xml;
  std::string message;
  int line;
  int column;
};

const ClashRow kClashRows[] = {
    {"OutputThenInput",
     Tree("    <Detect range_m=\"{target}\"/>\n"
          "    <MoveTo goal=\"{target}\"/>"),
     "blackboard key 'target' is a Pose3 here (MoveTo.goal), but test.xml:4:13 writes it as "
     "double (Detect.range_m)",
     5, 13},
    {"TwoOutputs",
     Tree("    <Detect range_m=\"{target}\"/>\n"
          "    <PlanPose pose=\"{target}\"/>"),
     "blackboard key 'target' is a Pose3 here (PlanPose.pose), but test.xml:4:13 writes it as "
     "double (Detect.range_m)",
     5, 15},
    {"TwoInputs",
     Tree("    <Wait range_m=\"{n}\"/>\n"
          "    <Count n=\"{n}\"/>"),
     "blackboard key 'n' is an int here (Count.n), but test.xml:4:11 reads it as double "
     "(Wait.range_m)",
     5, 12},
    {"NamedNodesAreNamed",
     Tree("    <Detect name=\"near\" range_m=\"{target}\"/>\n"
          "    <MoveTo name=\"go\" goal=\"{target}\"/>"),
     "blackboard key 'target' is a Pose3 here (go: MoveTo.goal), but test.xml:4:25 writes it as "
     "double (near: Detect.range_m)",
     5, 23},
    {"AcrossASubTreeRemap",
     Tree("    <Detect range_m=\"{target}\"/>\n"
          "    <SubTree ID=\"Fly\" goal=\"{target}\"/>",
          "<BehaviorTree ID=\"Fly\">\n"
          "  <MoveTo goal=\"{goal}\"/>\n"
          "</BehaviorTree>\n"),
     "blackboard key 'goal' is a Pose3 here (MoveTo.goal), but test.xml:4:13 writes it as "
     "double (Detect.range_m as {target})",
     9, 11},
    {"AcrossAutoremap",
     Tree("    <Detect range_m=\"{target}\"/>\n"
          "    <SubTree ID=\"Fly\" _autoremap=\"true\"/>",
          "<BehaviorTree ID=\"Fly\">\n"
          "  <MoveTo goal=\"{target}\"/>\n"
          "</BehaviorTree>\n"),
     "blackboard key 'target' is a Pose3 here (MoveTo.goal), but test.xml:4:13 writes it as "
     "double (Detect.range_m)",
     9, 11},
    {"ThroughTheRootScope",
     Tree("    <Detect range_m=\"{target}\"/>\n"
          "    <SubTree ID=\"Fly\"/>",
          "<BehaviorTree ID=\"Fly\">\n"
          "  <PlanPose pose=\"{@target}\"/>\n"
          "</BehaviorTree>\n"),
     "blackboard key '@target' is a Pose3 here (PlanPose.pose), but test.xml:4:13 writes it as "
     "double (Detect.range_m as {target})",
     9, 13},
    {"EqualsShorthandNamesThePortsOwnKey",
     Tree("    <Detect range_m=\"{=}\"/>\n"
          "    <Count n=\"{range_m}\"/>"),
     "blackboard key 'range_m' is an int here (Count.n), but test.xml:4:13 writes it as double "
     "(Detect.range_m)",
     5, 12},
    {"DefaultKeyIsAtTheElement",
     Tree("    <Track/>\n"
          "    <Wait range_m=\"{p_WT}\"/>"),
     "blackboard key 'p_WT' is a double here (Wait.range_m), but test.xml:4:5 writes it as Pose3 "
     "(Track.p_WT, its default)",
     5, 11},
    {"TypedKeyStaysTypedPastAStringPort",
     Tree("    <Detect range_m=\"{k}\"/>\n"
          "    <Say text=\"{k}\"/>\n"
          "    <MoveTo goal=\"{k}\"/>"),
     "blackboard key 'k' is a Pose3 here (MoveTo.goal), but test.xml:4:13 writes it as double "
     "(Detect.range_m)",
     6, 13},
    {"TypedKeyStaysTypedPastAnAnyTypePort",
     Tree("    <Detect range_m=\"{k}\"/>\n"
          "    <SetBlackboard output_key=\"{k}\" value=\"1\"/>\n"
          "    <MoveTo goal=\"{k}\"/>"),
     "blackboard key 'k' is a Pose3 here (MoveTo.goal), but test.xml:4:13 writes it as double "
     "(Detect.range_m)",
     6, 13},
    {"ScriptWritesDoNotOpenAKey",
     Tree("    <Detect range_m=\"{k}\"/>\n"
          "    <Script code=\"k := 'text'\"/>\n"
          "    <Count n=\"{k}\"/>"),
     "blackboard key 'k' is an int here (Count.n), but test.xml:4:13 writes it as double "
     "(Detect.range_m)",
     6, 12},
};

void PrintTo(const ClashRow& row, std::ostream* out) {
  *out << row.name;
}

class BlackboardTypeClash : public ::testing::TestWithParam<ClashRow> {};

TEST_P(BlackboardTypeClash, NamesBothPortsAndWhereTheyAre) {
  const ClashRow& row = GetParam();
  // Given a tree whose ports disagree on a key, when it loads,
  const LoadError error = test::LoadErrorOf(MakeFactory(), row.xml);
  // then the one problem is at the later port and names the earlier one with its position.
  ASSERT_EQ(error.diagnostics().size(), 1u) << error.what();
  const Diagnostic& clash = error.diagnostics()[0];
  EXPECT_EQ(clash.message, row.message);
  EXPECT_EQ(clash.location.file, "test.xml");
  EXPECT_EQ(clash.location.line, row.line) << clash.ToString();
  EXPECT_EQ(clash.location.column, row.column) << clash.ToString();
}

INSTANTIATE_TEST_SUITE_P(EveryKindOfClash, BlackboardTypeClash, ::testing::ValuesIn(kClashRows),
                         [](const ::testing::TestParamInfo<ClashRow>& info) {
                           return std::string(info.param.name);
                         });

struct AcceptRow {
  const char* name;
  std::string xml;
};

const AcceptRow kAcceptRows[] = {
    {"SameTypeEverywhere", Tree("    <Detect range_m=\"{k}\"/>\n"
                                "    <Wait range_m=\"{k}\"/>")},
    // Each SubTree has its own scope: 'target' in Fly is not the main tree's.
    {"PrivateSubTreeKeysWithTheSameName", Tree("    <Detect range_m=\"{target}\"/>\n"
                                               "    <SubTree ID=\"Fly\"/>",
                                               "<BehaviorTree ID=\"Fly\">\n"
                                               "  <Sequence>\n"
                                               "    <PlanPose pose=\"{target}\"/>\n"
                                               "    <MoveTo goal=\"{target}\"/>\n"
                                               "  </Sequence>\n"
                                               "</BehaviorTree>\n")},
    {"RemapToKeysOfTheSameType", Tree("    <PlanPose pose=\"{target}\"/>\n"
                                      "    <SubTree ID=\"Fly\" goal=\"{target}\"/>\n"
                                      "    <Detect range_m=\"{goal}\"/>",
                                      "<BehaviorTree ID=\"Fly\">\n"
                                      "  <MoveTo goal=\"{goal}\"/>\n"
                                      "</BehaviorTree>\n")},
    // A string port reads any value as text, whichever side of the typed ports it is on.
    {"StringReaderOfATypedKey", Tree("    <Detect range_m=\"{k}\"/>\n"
                                     "    <Say text=\"{k}\"/>")},
    // BehaviorTree.CPP's "string is a universal donor": a key first named by a string port
    // stays a string entry, which each typed port converts from text.
    {"KeyFirstNamedByAStringPortIsOpen", Tree("    <Label text=\"{k}\"/>\n"
                                              "    <Wait range_m=\"{k}\"/>\n"
                                              "    <Count n=\"{k}\"/>")},
    {"KeyFirstNamedByAnAnyTypePortIsOpen",
     Tree("    <SetBlackboard output_key=\"{k}\" value=\"3\"/>\n"
          "    <Wait range_m=\"{k}\"/>\n"
          "    <Count n=\"{k}\"/>")},
    {"UntypedModelPortIsAWildcard",
     Tree("    <External x=\"{k}\"/>\n"
          "    <Wait range_m=\"{k}\"/>\n"
          "    <Count n=\"{k}\"/>",
          "<TreeNodesModel>\n"
          "  <Action ID=\"External\"><input_port name=\"x\"/></Action>\n"
          "</TreeNodesModel>\n")},
    // BehaviorTree.CPP stores a SubTree's literal as a string: each reader converts it.
    {"SubTreeLiteralLeavesTheKeyOpen", Tree("    <SubTree ID=\"Wait3\" v=\"3\"/>",
                                            "<BehaviorTree ID=\"Wait3\">\n"
                                            "  <Sequence>\n"
                                            "    <Count n=\"{v}\"/>\n"
                                            "    <Wait range_m=\"{v}\"/>\n"
                                            "  </Sequence>\n"
                                            "</BehaviorTree>\n")},
    // Values the mission puts on the blackboard are unknown at load: a lone port never clashes.
    {"LonePortOnAKeyGivenAtRunTime", Tree("    <MoveTo goal=\"{given_by_the_mission}\"/>")},
};

void PrintTo(const AcceptRow& row, std::ostream* out) {
  *out << row.name;
}

class BlackboardTypesAgree : public ::testing::TestWithParam<AcceptRow> {};

TEST_P(BlackboardTypesAgree, TreeLoads) {
  const NodeFactory factory = MakeFactory();
  LoadOptions options;
  options.stub_unimplemented = true;
  EXPECT_NO_THROW(TreeLoader(factory).LoadText(GetParam().xml, options, "test.xml"));
}

INSTANTIATE_TEST_SUITE_P(Compatible, BlackboardTypesAgree, ::testing::ValuesIn(kAcceptRows),
                         [](const ::testing::TestParamInfo<AcceptRow>& info) {
                           return std::string(info.param.name);
                         });

TEST(BlackboardTypeCheck, CheckReportsAClashInsideASubTreeOnceWithTheFilesPositions) {
  // Given a file whose subtree clashes on its own key, built once as Main's subtree and once
  // as a tree of its own by CheckFile,
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "talon_blackboard_type_check.xml";
  std::ofstream(file) << Tree("    <SubTree ID=\"Fly\"/>",
                              "<BehaviorTree ID=\"Fly\">\n"
                              "  <Sequence>\n"
                              "    <Detect range_m=\"{target}\"/>\n"
                              "    <MoveTo goal=\"{target}\"/>\n"
                              "  </Sequence>\n"
                              "</BehaviorTree>\n");
  // when `talon check` checks it,
  const NodeFactory factory = MakeFactory();
  const std::vector<Diagnostic> problems =
      TreeLoader(factory).CheckFile(file.string(), LoadOptions{});
  std::filesystem::remove(file);
  // then the clash is reported once, in the compiler's form, with both positions.
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].ToString(),
            file.string() +
                ":10:13: error: blackboard key 'target' is a Pose3 here (MoveTo.goal), " + "but " +
                file.string() + ":9:13 writes it as double (Detect.range_m)");
}

}  // namespace
}  // namespace talon::bt
