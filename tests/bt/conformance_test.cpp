// Ticks each conformance tree (copied from BehaviorTree.CPP 4.10's recorded behaviour) and
// compares every tick's root status, status changes in order, and blackboard values with
// their integer/double kind against the expected lines.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bt/core/node_factory.hpp"
#include "bt/trace/tick_log_writer.hpp"
#include "bt/xml/tree_loader.hpp"

namespace talon::bt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path DataDir() {
  return fs::path(TALON_BT_TEST_DATA) / "conformance";
}

std::vector<std::string> ConformanceCases() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(DataDir() / "trees")) {
    if (entry.path().extension() == ".xml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

json ReadJson(const fs::path& path) {
  std::ifstream file(path);
  return json::parse(file);
}

std::vector<json> ReadJsonLines(std::istream& in) {
  std::vector<json> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(json::parse(line));
  }
  return lines;
}

// Equal as values and as kinds: 11 and 11.0 differ, as they do in the oracle.
bool SameTypedValue(const json& a, const json& b) {
  if (a.is_number_float() != b.is_number_float()) return false;
  if (a.is_number_float()) return std::abs(a.get<double>() - b.get<double>()) < 1e-9;
  return a == b;
}

class Conformance : public ::testing::TestWithParam<std::string> {};

TEST_P(Conformance, MatchesBehaviorTreeCppTickByTick) {
  // Given the tree and what BehaviorTree.CPP 4.10 did with it,
  const std::string name = GetParam();
  const json manifest = ReadJson(DataDir() / "expected" / (name + ".nodes.json"));
  std::ifstream expected_file(DataDir() / "expected" / (name + ".jsonl"));
  const std::vector<json> expected = ReadJsonLines(expected_file);
  NodeFactory factory;
  Tree tree = TreeLoader(factory).LoadFile((DataDir() / "trees" / (name + ".xml")).string());

  // the uids and paths are BehaviorTree.CPP's,
  for (const auto& [uid, node] : manifest["nodes"].items()) {
    const TreeNode* ours = tree.FindNode(std::stoi(uid));
    ASSERT_NE(ours, nullptr) << "uid " << uid;
    EXPECT_EQ(ours->path(), node["path"].get<std::string>()) << "uid " << uid;
    EXPECT_EQ(ours->registration_id(), node["registration"].get<std::string>());
  }

  // when ticked as many times,
  std::ostringstream log;
  TickLogWriter writer(log, tree, manifest["bb_keys"].get<std::vector<std::string>>());
  tree.AddObserver(writer);
  const int ticks = manifest["ticks"].get<int>();
  for (int tick = 1; tick <= ticks; ++tick)
    tree.TickOnce(0.0);
  std::istringstream ours_in(log.str());
  const std::vector<json> ours = ReadJsonLines(ours_in);

  // then every tick matches exactly.
  ASSERT_EQ(ours.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE("tick " + std::to_string(i + 1));
    EXPECT_EQ(ours[i]["root"], expected[i]["root"]);
    EXPECT_EQ(ours[i]["changes"], expected[i]["changes"])
        << "ours:     " << ours[i]["changes"].dump()
        << "\nexpected: " << expected[i]["changes"].dump();
    EXPECT_FALSE(ours[i].contains("error")) << ours[i]["error"];
    for (const auto& [key, value] : expected[i]["bb"].items()) {
      EXPECT_TRUE(SameTypedValue(ours[i]["bb"][key], value))
          << key << ": ours " << ours[i]["bb"][key].dump() << ", expected " << value.dump();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BehaviorTreeCpp, Conformance, ::testing::ValuesIn(ConformanceCases()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace talon::bt
