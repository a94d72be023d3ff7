#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "bt/core/tree.hpp"

namespace talon::bt {

/// Writes one JSON line per tick in the format of the BehaviorTree.CPP conformance files
/// (tests/bt/conformance/README.md): {"tick", "root", "changes": [[uid, name, from, to]...],
/// "bb": {key: typed value}}, so that two engines, or two versions of a tree, can be diffed
/// tick by tick.
class TickLogWriter : public TreeObserver {
 public:
  /// `bb_keys`: entries to record after each tick ("key", or "instance/key" for a SubTree).
  TickLogWriter(std::ostream& out, const Tree& tree, std::vector<std::string> bb_keys);

  void OnStatusChange(const TreeNode& node, NodeStatus previous, NodeStatus next,
                      double time_s) override;
  void OnTickEnd(std::int64_t tick, double time_s, NodeStatus root_status) override;
  void OnError(const TickError& error, double time_s) override;

 private:
  std::ostream& out_;
  const Tree& tree_;
  std::vector<std::string> bb_keys_;
  nlohmann::json changes_ = nlohmann::json::array();
  std::string error_;
};

}  // namespace talon::bt
