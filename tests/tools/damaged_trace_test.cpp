// `talon view`, `view --tty` and `trace export` on damaged traces: each refuses the file with
// one `file:line:` error and exit 2, where before the fix they overflowed the stack or ran for
// hours (a node its own child, a cycle, a 100,000-deep chain, a 100,000-deep line).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "talon_runner.hpp"

namespace {

using talon::tools::test::CommandResult;
using talon::tools::test::Talon;

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("talon_damaged_trace_" + name)).string();
}

std::string Node(int uid, const std::vector<int>& children) {
  std::string list;
  for (const int child : children)
    list += (list.empty() ? "" : ",") + std::to_string(child);
  return R"({"uid":)" + std::to_string(uid) + R"(,"name":"n)" + std::to_string(uid) +
         R"(","path":"n)" + std::to_string(uid) +
         R"(","type":"Sequence","kind":"Control","ports":{},"children":[)" + list + "]}";
}

std::string Header(const std::string& nodes) {
  return R"({"type":"header","format":"talon-trace","version":1,"tree":{"main_tree_id":"T"},)"
         R"("nodes":[)" +
         nodes + "]}";
}

const char* const kTick =
    R"({"type":"tick","tick":1,"t":0.0,"ticked":[1],"changes":[[1,"IDLE","RUNNING"]],"bb":{}})";

std::string WriteTrace(const std::string& name, const std::vector<std::string>& lines) {
  const std::string path = TempPath(name + ".jsonl");
  std::ofstream out(path);
  for (const std::string& line : lines)
    out << line << '\n';
  return path;
}

// Every verb that reads a trace, on `path`.
std::vector<std::string> TraceVerbs(const std::string& path) {
  return {"view " + path + " -o " + TempPath("page.html"), "view --tty " + path,
          "trace export " + path + " --perfetto " + TempPath("out.json") + " --btlog " +
              TempPath("out.btlog")};
}

// Each verb exits 2 with one line naming the file and line 1, and saying `why`.
void ExpectRefused(const std::string& path, const std::string& why) {
  for (const std::string& verb : TraceVerbs(path)) {
    const CommandResult run = Talon(verb);
    EXPECT_EQ(run.exit_code, 2) << verb << "\n" << run.output;
    EXPECT_NE(run.output.find(path + ":1: "), std::string::npos) << verb << "\n" << run.output;
    EXPECT_NE(run.output.find(why), std::string::npos) << verb << "\n" << run.output;
    EXPECT_EQ(run.output.find('\n'), run.output.size() - 1) << verb << "\n" << run.output;
  }
}

TEST(DamagedTrace, ANodeThatIsItsOwnChildIsRefused) {
  const std::string path = WriteTrace("self_child", {Header(Node(1, {1})), kTick});
  ExpectRefused(path, "node 1 lists itself as a child");
}

TEST(DamagedTrace, ACycleOfNodesIsRefused) {
  // given: 1 -> 2 -> 3 -> 1, so no node is the root
  const std::string all_on_cycle =
      WriteTrace("cycle", {Header(Node(1, {2}) + "," + Node(2, {3}) + "," + Node(3, {1})), kTick});
  ExpectRefused(all_on_cycle, "the nodes form a cycle");
  // given: a root 1 -> 2, and 3 -> 4 -> 3 beside it, which the root never reaches
  const std::string beside_a_root = WriteTrace(
      "cycle_beside_root",
      {Header(Node(1, {2}) + "," + Node(2, {}) + "," + Node(3, {4}) + "," + Node(4, {3})), kTick});
  ExpectRefused(beside_a_root, "is on a cycle of nodes");
}

TEST(DamagedTrace, ANodeWithTwoParentsOrAnUnlistedChildIsRefused) {
  const std::string two_parents = WriteTrace(
      "two_parents", {Header(Node(1, {2, 3}) + "," + Node(2, {3}) + "," + Node(3, {})), kTick});
  ExpectRefused(two_parents, "node 3 is a child of both node 1 and node 2");
  const std::string unlisted = WriteTrace("unlisted_child", {Header(Node(1, {9})), kTick});
  ExpectRefused(unlisted, "node 1 lists child 9, which the header does not list");
}

TEST(DamagedTrace, AChainOfAHundredThousandNodesIsRefused) {
  constexpr int kNodes = 100000;
  std::string nodes;
  for (int uid = 1; uid <= kNodes; ++uid) {
    nodes += (uid == 1 ? "" : ",") +
             Node(uid, uid < kNodes ? std::vector<int>{uid + 1} : std::vector<int>{});
  }
  const std::string path = WriteTrace("chain", {Header(nodes), kTick});
  ExpectRefused(path, "the tree nests deeper than 2000 levels");
}

TEST(DamagedTrace, AHeaderNestedAHundredThousandLevelsIsRefused) {
  constexpr int kLevels = 100000;
  std::string run;
  for (int level = 0; level < kLevels; ++level)
    run += R"({"a":)";
  run += "1" + std::string(kLevels, '}');
  std::string header = Header(Node(1, {}));
  header.pop_back();  // reopen it for the "run" object
  header += R"(,"run":)" + run + "}";
  const std::string path = WriteTrace("deep_header", {header});
  ExpectRefused(path, "not a talon-trace: the line nests deeper than 64 levels");
}

TEST(DamagedTrace, ADeeplyNestedLaterLineIsSkippedWithAWarning) {
  // A damaged line after a good header is skipped and named, as a truncated last line is.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string path = WriteTrace("deep_line", {Header(Node(1, {})), deep, kTick});
  for (const std::string& verb : TraceVerbs(path)) {
    const CommandResult run = Talon(verb);
    EXPECT_EQ(run.exit_code, 0) << verb << "\n" << run.output;
    EXPECT_NE(run.output.find("warning: " + path + ":2: nests deeper than 64 levels"),
              std::string::npos)
        << verb << "\n"
        << run.output;
  }
}

// Found by tests/fuzz/trace_fuzz: a field of the wrong type threw nlohmann's type_error out of
// the reader, so every verb ended with exit 1 and "[json.exception.type_error.302] type must be
// string, but is number" instead of refusing or skipping the line.
TEST(DamagedTrace, AFirstLineWhoseTypeIsNotAStringIsRefused) {
  const std::string path = WriteTrace("numeric_type_first", {R"({"type":7})", kTick});
  ExpectRefused(path, "not a talon-trace: the first line must be a header record");
}

TEST(DamagedTrace, ALaterRecordWhoseTypeIsNotAStringIsSkippedWithAWarning) {
  const std::string path =
      WriteTrace("numeric_type_later", {Header(Node(1, {})), R"({"type":7,"t":0})", kTick});
  for (const std::string& verb : TraceVerbs(path)) {
    const CommandResult run = Talon(verb);
    EXPECT_EQ(run.exit_code, 0) << verb << "\n" << run.output;
    EXPECT_NE(run.output.find("warning: " + path + ":2: a record whose \"type\" is not a string"),
              std::string::npos)
        << verb << "\n"
        << run.output;
  }
}

TEST(DamagedTrace, ATickNumberedByAHugeFloatIsSkippedWithAWarning) {
  // Found by trace_fuzz under UBSan: 1e114 read as a whole number is undefined behaviour.
  const std::string path = WriteTrace(
      "float_tick",
      {Header(Node(1, {})),
       R"({"type":"tick","tick":1e114,"t":0.0,"ticked":[1.5],"changes":[],"bb":{}})", kTick});
  for (const std::string& verb : TraceVerbs(path)) {
    const CommandResult run = Talon(verb);
    EXPECT_EQ(run.exit_code, 0) << verb << "\n" << run.output;
    EXPECT_NE(run.output.find("warning: " + path + ":2:"), std::string::npos) << verb << "\n"
                                                                              << run.output;
  }
}

TEST(DamagedTrace, HeaderFieldsOfTheWrongTypeStillExportToGroot2) {
  // given a header whose tree and subtree list hold numbers where the exports read strings
  std::string header = Header(Node(1, {}));
  header.pop_back();
  header += R"(,"subtrees":[{"instance":1,"tree_id":2},3]})";
  const std::size_t tree_at = header.find(R"("tree":{"main_tree_id":"T"})");
  ASSERT_NE(tree_at, std::string::npos);
  header.replace(tree_at, std::string(R"("tree":{"main_tree_id":"T"})").size(),
                 R"("tree":{"main_tree_id":5})");
  const std::string path = WriteTrace("numeric_header_fields", {header, kTick});
  // when exported, then the root's name stands for the tree's ID
  const CommandResult run =
      Talon("trace export " + path + " --btlog " + TempPath("numeric_fields.btlog"));
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

}  // namespace
