#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "bt/core/tree_observer.hpp"

namespace talon::bt {

/// State shared by every node of one tree: the mission clock of the tick in progress and
/// the observers. Nodes reach it through TreeNode, never through globals.
class TreeContext {
 public:
  double now_s() const { return now_s_; }
  std::int64_t tick() const { return tick_; }

  void AddObserver(TreeObserver& observer);
  void RemoveObserver(TreeObserver& observer);
  bool has_observers() const { return !observers_.empty(); }
  const std::vector<TreeObserver*>& observers() const { return observers_; }

  void NotifyStatus(const TreeNode& node, NodeStatus previous, NodeStatus next) {
    for (TreeObserver* observer : observers_) {
      observer->OnStatusChange(node, previous, next, now_s_);
    }
  }

  bool records_ticked() const { return record_ticked_; }
  void MarkTicked(int uid) {
    if (uid < static_cast<int>(ticked_flags_.size()) && !ticked_flags_[uid]) {
      ticked_flags_[uid] = 1;
      ticked_uids_.push_back(uid);
    }
  }
  /// Nodes ticked in the current (or last) tick, each once, in first-tick order.
  const std::vector<int>& ticked_uids() const { return ticked_uids_; }

  /// Called by Tree at the start of each tick.
  void BeginTick(double now_s, int node_count);

 private:
  std::vector<TreeObserver*> observers_;
  std::vector<std::uint8_t> ticked_flags_;
  std::vector<int> ticked_uids_;
  double now_s_ = 0.0;
  std::int64_t tick_ = 0;
  bool record_ticked_ = false;
};

}  // namespace talon::bt
