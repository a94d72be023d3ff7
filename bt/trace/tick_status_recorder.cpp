#include "bt/trace/tick_status_recorder.hpp"

#include <algorithm>

namespace talon::bt {

TickStatusRecorder::TickStatusRecorder(Tree& tree)
    : tree_(tree), reached_(tree.nodes().size() + 1), changed_(tree.nodes().size() + 1) {
  tree_.AddObserver(*this);
}

TickStatusRecorder::~TickStatusRecorder() {
  tree_.RemoveObserver(*this);
}

void TickStatusRecorder::OnTickStart(std::int64_t, double) {
  std::fill(changed_.begin(), changed_.end(), false);
}

void TickStatusRecorder::OnStatusChange(const TreeNode& node, NodeStatus, NodeStatus next, double) {
  if (next == NodeStatus::kIdle) return;
  reached_[static_cast<std::size_t>(node.uid())] = next;
  changed_[static_cast<std::size_t>(node.uid())] = true;
}

NodeStatus TickStatusRecorder::ShownStatus(const TreeNode& node) const {
  const auto uid = static_cast<std::size_t>(node.uid());
  return changed_[uid] ? reached_[uid] : node.status();
}

bool TickStatusRecorder::WasTicked(const TreeNode& node) const {
  const std::vector<int>& ticked = tree_.ticked_uids();
  return std::find(ticked.begin(), ticked.end(), node.uid()) != ticked.end();
}

}  // namespace talon::bt
