// Observers: every status change in BehaviorTree.CPP's order with its mission time, tick
// start and end, the nodes a tick visited, and the JSON-lines TraceWriter.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "bt/trace/tick_log_writer.hpp"
#include "bt/trace/tick_status_recorder.hpp"
#include "bt/trace/trace_writer.hpp"
#include "bt/trace/tree_printer.hpp"
#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using nlohmann::json;
using test::List;
using test::TreeTest;

/// Records the observer calls as text, in order.
class CallLog : public TreeObserver {
 public:
  explicit CallLog(bool wants_ticked = false) : wants_ticked_(wants_ticked) {}
  void OnTickStart(std::int64_t tick, double time_s) override {
    calls.push_back("start " + std::to_string(tick) + " @" + json(time_s).dump());
  }
  void OnStatusChange(const TreeNode& node, NodeStatus previous, NodeStatus next,
                      double time_s) override {
    calls.push_back(std::to_string(node.uid()) + " " + std::string(ToString(previous)) + "->" +
                    std::string(ToString(next)) + " @" + json(time_s).dump());
  }
  void OnTickEnd(std::int64_t tick, double time_s, NodeStatus root_status) override {
    calls.push_back("end " + std::to_string(tick) + " @" + json(time_s).dump() + " " +
                    std::string(ToString(root_status)));
  }
  bool WantsTickedNodes() const override { return wants_ticked_; }

  std::vector<std::string> calls;

 private:
  bool wants_ticked_;
};

std::vector<json> ParseLines(const std::string& text) {
  std::vector<json> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    lines.push_back(json::parse(line));
  return lines;
}

class ObserverTest : public TreeTest {};

TEST_F(ObserverTest, ReportsTickStartChangesAndTickEndInOrderWithMissionTime) {
  LoadMain(R"(<Sequence name="seq">
      <TestAction name="a1" script="RUNNING,SUCCESS"/>
      <AlwaysSuccess name="a2"/>
    </Sequence>)");
  CallLog log;
  tree_->AddObserver(log);
  // t (s) | calls
  // 0.5   | start 1, seq I->R, a1 I->R, end 1 RUNNING
  // 0.75  | start 2, a1 R->S, a2 I->S, a1 S->I, a2 S->I, seq R->S, seq S->I, end 2 SUCCESS
  Tick(0.5);
  Tick(0.75);
  EXPECT_EQ(log.calls,
            (List{"start 1 @0.5", "1 IDLE->RUNNING @0.5", "2 IDLE->RUNNING @0.5",
                  "end 1 @0.5 RUNNING", "start 2 @0.75", "2 RUNNING->SUCCESS @0.75",
                  "3 IDLE->SUCCESS @0.75", "2 SUCCESS->IDLE @0.75", "3 SUCCESS->IDLE @0.75",
                  "1 RUNNING->SUCCESS @0.75", "1 SUCCESS->IDLE @0.75", "end 2 @0.75 SUCCESS"}));
  EXPECT_EQ(tree_->tick_count(), 2);
}

TEST_F(ObserverTest, EveryObserverHearsEveryChangeAndARemovedOneNoLonger) {
  LoadMain(R"(<AlwaysSuccess name="s"/>)");
  CallLog first;
  CallLog second;
  tree_->AddObserver(first);
  tree_->AddObserver(second);
  Tick(1.0);
  EXPECT_EQ(first.calls, second.calls);
  EXPECT_EQ(first.calls.size(), 4u);  // start, I->S, S->I, end
  tree_->RemoveObserver(first);
  Tick(2.0);
  EXPECT_EQ(first.calls.size(), 4u);
  EXPECT_EQ(second.calls.size(), 8u);
}

TEST_F(ObserverTest, HaltOutsideATickIsReportedToo) {
  LoadMain(R"(<TestAction name="a" script="RUNNING"/>)");
  CallLog log;
  tree_->AddObserver(log);
  Tick(3.0);
  tree_->Halt();
  EXPECT_EQ(log.calls.back(), "1 RUNNING->IDLE @3.0");
}

TEST_F(ObserverTest, TickedNodesListEachVisitedNodeOnceInFirstTickOrder) {
  // Given a Repeat that ticks its child twice in one tick (a RUNNING cycle, then a new one),
  LoadMain(R"(<Sequence name="seq">
      <Repeat name="rep" num_cycles="2">
        <TestAction name="a" script="RUNNING,SUCCESS"/>
      </Repeat>
      <Fallback name="fb">
        <AlwaysSuccess name="s"/>
        <AlwaysFailure name="never"/>
      </Fallback>
    </Sequence>)");
  CallLog log(/*wants_ticked=*/true);
  tree_->AddObserver(log);
  // uid: seq 1, rep 2, a 3, fb 4, s 5, never 6
  // tick | ticked
  // 1    | 1, 2, 3
  // 2    | 1, 2, 3, 4, 5        (a twice, listed once; `never` not visited)
  Tick();
  EXPECT_EQ(tree_->ticked_uids(), (std::vector<int>{1, 2, 3}));
  Tick();
  EXPECT_EQ(tree_->ticked_uids(), (std::vector<int>{1, 2, 3, 4, 5}));
}

TEST_F(ObserverTest, TickedNodesAreNotRecordedWhenNoObserverWantsThem) {
  LoadMain(R"(<AlwaysSuccess name="s"/>)");
  CallLog log(/*wants_ticked=*/false);
  tree_->AddObserver(log);
  Tick();
  EXPECT_TRUE(tree_->ticked_uids().empty());
}

TEST_F(ObserverTest, TickStatusRecorderShowsWhatEachNodeDidThisTick) {
  LoadMain(R"(<Sequence name="seq">
      <AlwaysSuccess name="s"/>
      <TestAction name="a" script="RUNNING,FAILURE"/>
      <AlwaysSuccess name="never"/>
    </Sequence>)");
  TickStatusRecorder shown(*tree_);
  Tick();
  Tick();
  // Tick 2: every node is IDLE again, but the display shows what happened.
  EXPECT_EQ(shown.ShownStatus(Node("seq")), NodeStatus::kFailure);
  EXPECT_EQ(shown.ShownStatus(Node("a")), NodeStatus::kFailure);
  // s only went SUCCESS->IDLE this tick (it succeeded on tick 1): nothing to show.
  EXPECT_EQ(shown.ShownStatus(Node("s")), NodeStatus::kIdle);
  EXPECT_TRUE(shown.WasTicked(Node("a")));
  EXPECT_FALSE(shown.WasTicked(Node("s")));
  EXPECT_FALSE(shown.WasTicked(Node("never")));
}

TEST_F(ObserverTest, TraceWriterHeaderDescribesTheTreeAndEachTickIsAJsonLine) {
  // Given a tree with a SubTree writing the blackboard on both sides of the boundary,
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <Script name="init" code="n := 1"/>
      <SubTree ID="Work" name="w" out="{result}"/>
      <TestAction name="a" script="RUNNING,SUCCESS"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Work">
    <Script name="calc" code="out := 'done'; local := 2"/>
  </BehaviorTree>
</root>)";
  Load(xml);
  std::ostringstream out;
  {
    TraceWriter trace(out, *tree_, json{{"scenario", "unit"}, {"seed", 7}});
    Tick(0.25);
    Tick(0.5);
  }
  // when parsed, then line 1 is the header,
  const std::vector<json> lines = ParseLines(out.str());
  ASSERT_EQ(lines.size(), 3u);
  const json& header = lines[0];
  EXPECT_EQ(header["type"], "header");
  EXPECT_EQ(header["format"], "talon-trace");
  EXPECT_EQ(header["version"], 1);
  EXPECT_EQ(header["tree"]["main_tree_id"], "Main");
  EXPECT_EQ(header["tree"]["xml"], xml);
  EXPECT_EQ(header["run"]["seed"], 7);
  ASSERT_EQ(header["nodes"].size(), 5u);
  // uid 1 seq, 2 init, 3 w, 4 w/calc, 5 a
  EXPECT_EQ(header["nodes"][0]["children"], (json{2, 3, 5}));
  EXPECT_EQ(header["nodes"][1]["ports"]["code"], "n := 1");
  EXPECT_EQ(header["nodes"][2]["kind"], "SubTree");
  EXPECT_EQ(header["nodes"][2]["children"], (json{4}));
  EXPECT_EQ(header["nodes"][3]["path"], "w/calc");
  EXPECT_EQ(header["nodes"][3]["type"], "Script");
  EXPECT_EQ(header["subtrees"][1]["instance"], "w");
  // and each tick line lists the nodes ticked, the changes in order and the writes.
  const json& tick1 = lines[1];
  EXPECT_EQ(tick1["type"], "tick");
  EXPECT_EQ(tick1["tick"], 1);
  EXPECT_EQ(tick1["t"], 0.25);
  EXPECT_EQ(tick1["root"], "RUNNING");
  EXPECT_EQ(tick1["ticked"], (json{1, 2, 3, 4, 5}));
  EXPECT_EQ(tick1["changes"][0], (json{1, "IDLE", "RUNNING"}));
  EXPECT_EQ(tick1["bb"]["n"], 1);
  EXPECT_EQ(tick1["bb"]["result"], "done");
  EXPECT_EQ(tick1["bb"]["w/local"], 2);
  const json& tick2 = lines[2];
  EXPECT_EQ(tick2["root"], "SUCCESS");
  EXPECT_EQ(tick2["ticked"], (json{1, 5}));
  EXPECT_EQ(tick2["changes"].back(), (json{1, "SUCCESS", "IDLE"}));
  EXPECT_TRUE(tick2["bb"].empty()) << tick2["bb"].dump();
}

TEST_F(ObserverTest, TraceWriterRecordsFailureReasonsAndErrors) {
  LoadMain(R"(<Sequence name="seq">
      <Timeout name="to" msec="100"><TestAction name="a" script="RUNNING"/></Timeout>
    </Sequence>)");
  std::ostringstream out;
  {
    TraceWriter trace(out, *tree_);
    Tick(0.0);
    Tick(0.125);
  }
  const std::vector<json> lines = ParseLines(out.str());
  ASSERT_EQ(lines.size(), 3u);
  bool found = false;
  for (const json& change : lines[2]["changes"]) {
    if (change[0] == 2 && change[2] == "FAILURE") {
      ASSERT_EQ(change.size(), 4u) << change.dump();
      EXPECT_NE(change[3].get<std::string>().find("timed out"), std::string::npos);
      found = true;
    }
  }
  EXPECT_TRUE(found) << lines[2].dump();

  LoadMain(R"(<Script name="bad" code="x := never_written"/>)");
  std::ostringstream errors;
  {
    TraceWriter trace(errors, *tree_);
    Tick(1.0);
  }
  const std::vector<json> error_lines = ParseLines(errors.str());
  ASSERT_EQ(error_lines.size(), 3u);  // header, error, tick
  EXPECT_EQ(error_lines[1]["type"], "error");
  EXPECT_EQ(error_lines[1]["uid"], 1);
  EXPECT_EQ(error_lines[1]["path"], "bad");
  EXPECT_EQ(error_lines[2]["root"], "FAILURE");
}

TEST_F(ObserverTest, TickLogWriterWritesTheConformanceFormat) {
  // Given a tree with an integer, a double, a subtree entry, a missing key and a fault,
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <Script name="init" code="i := 2; d := i * 1.5"/>
      <SubTree ID="Sub" name="sub"/>
      <Script name="bad" code="x := fault_on_second_tick"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><Script name="local" code="k := 'v'"/></BehaviorTree>
</root>)");
  std::ostringstream out;
  TickLogWriter writer(out, *tree_, {"i", "d", "sub/k", "missing"});
  tree_->AddObserver(writer);
  Board().Set("fault_on_second_tick", 1);
  Tick();
  Board().Find("fault_on_second_tick")->Clear();
  Tick();
  const std::vector<json> lines = ParseLines(out.str());
  ASSERT_EQ(lines.size(), 2u);
  // then each line has the tick, the root, the changes as [uid, name, from, to] and typed bb,
  EXPECT_EQ(lines[0]["tick"], 1);
  EXPECT_EQ(lines[0]["root"], "SUCCESS");
  EXPECT_EQ(lines[0]["changes"][0], (json{1, "seq", "IDLE", "RUNNING"}));
  EXPECT_TRUE(lines[0]["bb"]["i"].is_number_integer());
  EXPECT_TRUE(lines[0]["bb"]["d"].is_number_float());
  EXPECT_EQ(lines[0]["bb"]["d"], 3.0);
  EXPECT_EQ(lines[0]["bb"]["sub/k"], "v");
  EXPECT_TRUE(lines[0]["bb"]["missing"].is_null());
  EXPECT_FALSE(lines[0].contains("error"));
  // and a tick that faulted carries "error".
  EXPECT_EQ(lines[1]["root"], "FAILURE");
  ASSERT_TRUE(lines[1].contains("error"));
  EXPECT_NE(lines[1]["error"].get<std::string>().find("fault_on_second_tick"), std::string::npos);
}

TEST_F(ObserverTest, PrintTreeDrawsOneMarkedLinePerNode) {
  LoadMain(R"(<Sequence name="seq">
      <AlwaysSuccess name="ok"/>
      <TestAction name="run" script="RUNNING"/>
      <AlwaysFailure name="later"/>
    </Sequence>)");
  TickStatusRecorder shown(*tree_);
  Tick();
  const std::string text = PrintTree(
      *tree_, [&](const TreeNode& node) { return shown.ShownStatus(node); },
      [&](const TreeNode& node) { return shown.WasTicked(node); });
  // then there are four lines, indented by depth, with py_trees' marks.
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u) << text;
  EXPECT_NE(lines[0].find(std::string(StatusMark(NodeStatus::kRunning))), std::string::npos);
  EXPECT_NE(lines[0].find("seq"), std::string::npos);
  EXPECT_NE(lines[1].find(std::string(StatusMark(NodeStatus::kSuccess))), std::string::npos);
  EXPECT_NE(lines[1].find("ok"), std::string::npos);
  EXPECT_GT(lines[1].find_first_not_of(' '), lines[0].find_first_not_of(' '));
  EXPECT_NE(lines[3].find(std::string(StatusMark(NodeStatus::kIdle))), std::string::npos);
  EXPECT_EQ(lines[3].find('<'), std::string::npos) << "never ticked: " << lines[3];
  EXPECT_NE(lines[2].find('<'), std::string::npos) << "ticked: " << lines[2];
}

}  // namespace
}  // namespace talon::bt
