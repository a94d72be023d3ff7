// `talon view` and `talon trace export` run as a user would, on the viewer's fixtures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "talon_runner.hpp"
#include "tools/viewer/trace_columns.hpp"

namespace {

using talon::tools::test::CommandResult;
using talon::tools::test::Talon;

std::string Fixture(const std::string& name) {
  return std::string(TALON_VIEWER_FIXTURES) + "/" + name;
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("talon_viewer_test_" + name)).string();
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(TalonView, WritesOneSelfContainedPage) {
  const std::string page = TempPath("mission.html");
  const CommandResult run = Talon("view " + Fixture("two_uav_mission.jsonl") + " -o " + page);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("2 UAV tree(s), 8 ticks"), std::string::npos) << run.output;
  const std::string html = ReadAll(page);
  EXPECT_NE(html.find("<script type=\"application/json\" id=\"trace-data\">"), std::string::npos);
  EXPECT_NE(html.find("function parseTrace"), std::string::npos);  // the logic inline
  EXPECT_NE(html.find("function drawTree"), std::string::npos);    // the DOM code inline
  // Nothing to fetch: no external script, stylesheet or image, and a policy forbidding it.
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);
  EXPECT_EQ(html.find("@TALON_"), std::string::npos);
  // The trace column-wise, and the modules in one classic script's scope, with no import left
  // to fetch and no export (a classic script runs before the frames' images are parsed).
  EXPECT_NE(html.find(R"("encoding":"talon-columns")"), std::string::npos);
  EXPECT_NE(html.find("function decodeColumn"), std::string::npos);
  EXPECT_EQ(html.find("import {"), std::string::npos);
  EXPECT_EQ(html.find("export "), std::string::npos);
}

// tests/viewer/trace_columns.test.mjs decodes fixtures/*.columns.json and compares them with
// the fixtures' lines; this keeps those files what talon writes. After a change of the
// encoding, write them again from the dump this prints.
TEST(TalonView, EmbedsTheColumnsThePageIsTestedOn) {
  for (const std::string name : {"two_uav_mission", "damaged"}) {
    std::ifstream in(Fixture(name + ".jsonl"));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
      lines.push_back(line);
    const nlohmann::json encoded = talon::viewer::EncodeTraceColumns(lines, name + ".jsonl");
    EXPECT_EQ(encoded, nlohmann::json::parse(ReadAll(Fixture(name + ".columns.json"))))
        << name << ": " << encoded.dump();
  }
}

TEST(TalonView, EmbeddedDataCannotCloseItsScriptTag) {
  const std::string trace = TempPath("script_in_value.jsonl");
  std::ofstream(trace) << R"({"type":"header","format":"talon-trace","version":1,"nodes":[)"
                       << R"({"uid":1,"name":"</script><b>x","path":"a","type":"AlwaysSuccess",)"
                       << R"("kind":"Action","ports":{},"children":[]}]})" << '\n';
  const std::string page = TempPath("script_in_value.html");
  ASSERT_EQ(Talon("view " + trace + " -o " + page).exit_code, 0);
  const std::string html = ReadAll(page);
  EXPECT_EQ(html.find("</script><b>"), std::string::npos);
  EXPECT_NE(html.find("\\u003c/script>\\u003cb>x"), std::string::npos);
}

TEST(TalonView, RefusesAnUnknownVersionOrANonTrace) {
  const CommandResult version =
      Talon("view " + Fixture("unknown_version.jsonl") + " -o " + TempPath("x.html"));
  EXPECT_EQ(version.exit_code, 2);
  EXPECT_NE(version.output.find("talon-trace version 2 is not one this talon reads"),
            std::string::npos)
      << version.output;
  const CommandResult other = Talon("view " + std::string(TALON_VIEWER_FIXTURES) +
                                    "/../package.json -o " + TempPath("x.html"));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.output.find("not a talon-trace"), std::string::npos) << other.output;
  EXPECT_EQ(Talon("view /no/such/trace.jsonl -o " + TempPath("x.html")).exit_code, 2);
}

TEST(TalonView, WarnsOfDamagedLinesAndStillWritesThePage) {
  const CommandResult run =
      Talon("view " + Fixture("damaged.jsonl") + " -o " + TempPath("damaged.html"));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("damaged.jsonl:3: not a JSON object"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("2 damaged lines"), std::string::npos) << run.output;
}

TEST(TalonView, NeedsExactlyOneOfPageOrTerminal) {
  EXPECT_EQ(Talon("view " + Fixture("two_uav_mission.jsonl")).exit_code, 2);
}

TEST(TalonViewTty, PrintsTheTreeWithStatusMarksAtATime) {
  const CommandResult run = Talon("view --tty " + Fixture("two_uav_mission.jsonl") + " --at 1.2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("UAV 0  tick 3  t=1 s  root RUNNING"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("    [✕] ApproachWhileInFrame 'approach' (target lost)  <"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("    [-] Land 'land'\n"), std::string::npos) << run.output;
  const CommandResult second = Talon("view --tty " + Fixture("two_uav_mission.jsonl") + " --uav 1");
  EXPECT_NE(second.output.find("[✓] Sequence 'sweep'"), std::string::npos) << second.output;
}

TEST(TalonViewTty, FollowsANodesStatusChanges) {
  const CommandResult run =
      Talon("view --tty " + Fixture("two_uav_mission.jsonl") + " --follow approach");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("tick 1  t=0 s  IDLE -> RUNNING\n"
                            "tick 3  t=1 s  RUNNING -> FAILURE  (target lost)\n"
                            "tick 3  t=1 s  FAILURE -> IDLE\n"),
            std::string::npos)
      << run.output;
  const CommandResult unknown =
      Talon("view --tty " + Fixture("two_uav_mission.jsonl") + " --follow nosuch");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("names no node"), std::string::npos);
}

TEST(TalonTraceExport, WritesPerfettoTraceEvents) {
  const std::string out = TempPath("perfetto.json");
  const CommandResult run =
      Talon("trace export " + Fixture("two_uav_mission.jsonl") + " --perfetto " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json trace = nlohmann::json::parse(ReadAll(out));
  int spans = 0;
  int counters = 0;
  bool approach_span = false;
  for (const nlohmann::json& event : trace.at("traceEvents")) {
    if (event["ph"] == "X") ++spans;
    if (event["ph"] == "C") ++counters;
    // approach: RUNNING from t=0 to its failure at t=1, on UAV 0's track, its own thread.
    if (event["ph"] == "X" && event["name"] == "approach") {
      approach_span = event["pid"] == 0 && event["tid"] == 4 && event["ts"] == 0 &&
                      event["dur"] == 1000000 && event["args"]["ended"] == "FAILURE";
    }
  }
  EXPECT_TRUE(approach_span);
  EXPECT_EQ(spans, 6);     // UAV 0: hunt, round, approach, search; UAV 1: sweep, search
  EXPECT_EQ(counters, 4);  // target, speed at tick 1; speed at 2; target at 4
}

TEST(TalonTraceExport, BtlogMustBeNamedForGroot2) {
  const CommandResult run =
      Talon("trace export " + Fixture("two_uav_mission.jsonl") + " --btlog " + TempPath("x.log"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("must end in .btlog"), std::string::npos) << run.output;
}

}  // namespace
