// Shared fixtures of the engine's unit tests: load a tree from XML text, tick it on a mission
// clock the test controls, and record every status change in BehaviorTree.CPP's order as
// "name X->Y" with one letter per status (I idle, R running, S success, F failure).
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bt/core/errors.hpp"
#include "bt/core/node_factory.hpp"
#include "bt/core/tree.hpp"
#include "bt/core/tree_observer.hpp"
#include "bt/xml/tree_loader.hpp"

namespace talon::bt::test {

inline char Letter(NodeStatus status) {
  switch (status) {
    case NodeStatus::kIdle:
      return 'I';
    case NodeStatus::kRunning:
      return 'R';
    case NodeStatus::kSuccess:
      return 'S';
    case NodeStatus::kFailure:
      return 'F';
    case NodeStatus::kSkipped:
      return 'K';
  }
  return '?';
}

/// Records every status change as "name X->Y", and the mission time it carried.
class ChangeRecorder : public TreeObserver {
 public:
  void OnStatusChange(const TreeNode& node, NodeStatus previous, NodeStatus next,
                      double time_s) override {
    changes_.push_back(node.name() + " " + Letter(previous) + "->" + Letter(next));
    times_.push_back(time_s);
  }

  /// The changes since the last call.
  std::vector<std::string> Take() {
    std::vector<std::string> taken = std::move(changes_);
    changes_.clear();
    times_.clear();
    return taken;
  }
  const std::vector<double>& times() const { return times_; }

 private:
  std::vector<std::string> changes_;
  std::vector<double> times_;
};

/// `<root BTCPP_format="4"><BehaviorTree ID="Main">body</BehaviorTree></root>`.
inline std::string MainTree(const std::string& body) {
  return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n" + body +
         "\n</BehaviorTree>\n</root>\n";
}

/// The LoadError that loading `xml` throws; fails the test (and returns an empty error) when
/// it loads.
inline LoadError LoadErrorOf(const NodeFactory& factory, const std::string& xml,
                             const LoadOptions& options = {}) {
  try {
    TreeLoader(factory).LoadText(xml, options, "test.xml");
  } catch (const LoadError& error) {
    return error;
  }
  ADD_FAILURE() << "the tree loaded:\n" << xml;
  return LoadError(SourceLocation{}, "(the tree loaded)");
}

/// The declared port `port` of node type `type`; fails the test when there is none.
inline const PortInfo* PortOf(const NodeFactory& factory, std::string_view type,
                              std::string_view port) {
  const NodeManifest* manifest = factory.Find(type);
  if (manifest == nullptr) {
    ADD_FAILURE() << "no node type " << type;
    return nullptr;
  }
  const PortInfo* info = manifest->FindPort(port);
  if (info == nullptr) ADD_FAILURE() << type << " has no port " << port;
  return info;
}

/// A fixture owning a factory, one loaded tree and a recorder observing it.
class TreeTest : public ::testing::Test {
 protected:
  Tree& Load(const std::string& xml, const LoadOptions& options = {}) {
    tree_.emplace(TreeLoader(factory_).LoadText(xml, options, "test.xml"));
    tree_->AddObserver(recorder_);
    return *tree_;
  }
  /// Loads `<BehaviorTree ID="Main">body</BehaviorTree>`.
  Tree& LoadMain(const std::string& body, const LoadOptions& options = {}) {
    return Load(MainTree(body), options);
  }
  /// Ticks at mission time `now_s` (by default the time of the previous tick).
  NodeStatus Tick(std::optional<double> now_s = std::nullopt) {
    if (now_s) now_s_ = *now_s;
    return tree_->TickOnce(now_s_);
  }
  /// The changes recorded since the last call.
  std::vector<std::string> Changes() { return recorder_.Take(); }
  TreeNode& Node(std::string_view path) {
    TreeNode* node = tree_->FindNodeByPath(path);
    if (node == nullptr) throw std::runtime_error("no node '" + std::string(path) + "'");
    return *node;
  }
  Blackboard& Board() { return tree_->root_blackboard(); }

  NodeFactory factory_;
  ChangeRecorder recorder_;
  std::optional<Tree> tree_;
  double now_s_ = 0.0;
};

using List = std::vector<std::string>;

}  // namespace talon::bt::test
