#include "bt/trace/tick_status_recorder.hpp"

#include <algorithm>

namespace talon::bt {

TickStatusRecorder::TickStatusRecorder(Tree& tree)
    : tree_(tree),
      reached_(tree.nodes().size() + 1),
      changed_(tree.nodes().size() + 1),
      ticked_(tree.nodes().size() + 1) {
  tree_.AddObserver(*this);
}

TickStatusRecorder::~TickStatusRecorder() {
  tree_.RemoveObserver(*this);
}

void TickStatusRecorder::OnTickStart(std::int64_t, double) {
  std::fill(changed_.begin(), changed_.end(), false);
}

void TickStatusRecorder::OnTickEnd(std::int64_t, double, NodeStatus) {
  std::fill(ticked_.begin(), ticked_.end(), false);
  for (const int uid : tree_.ticked_uids())
    ticked_[static_cast<std::size_t>(uid)] = true;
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
  return ticked_[static_cast<std::size_t>(node.uid())];
}

}  // namespace talon::bt
