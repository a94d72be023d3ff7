#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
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

  /// Services the embedding program lends the tree's leaves (a mission's vehicle and world
  /// model), found by type, so leaves need no globals. The engine itself uses none; the
  /// provider keeps the service alive as long as the tree ticks.
  template <typename Service>
  void Provide(Service* service) {
    const void* tag = &service_tag<Service>;
    for (auto& [key, value] : services_) {
      if (key == tag) {
        value = service;
        return;
      }
    }
    services_.emplace_back(tag, service);
  }
  /// The service of that type, or nullptr when none was provided.
  template <typename Service>
  Service* Find() const {
    for (const auto& [key, value] : services_) {
      if (key == &service_tag<Service>) return static_cast<Service*>(value);
    }
    return nullptr;
  }

  /// Called by Tree at the start of each tick.
  void BeginTick(double now_s, int node_count);

 private:
  /// One address per service type: a type id that needs no RTTI.
  template <typename Service>
  static inline char service_tag = 0;  // not const: distinct addresses guaranteed

  std::vector<TreeObserver*> observers_;
  std::vector<std::pair<const void*, void*>> services_;
  std::vector<std::uint8_t> ticked_flags_;
  std::vector<int> ticked_uids_;
  double now_s_ = 0.0;
  std::int64_t tick_ = 0;
  bool record_ticked_ = false;
};

}  // namespace talon::bt
