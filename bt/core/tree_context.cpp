#include "bt/core/tree_context.hpp"

#include "bt/core/tree_node.hpp"

namespace talon::bt {

void TreeContext::AddObserver(TreeObserver& observer) {
  if (std::find(observers_.begin(), observers_.end(), &observer) == observers_.end()) {
    observers_.push_back(&observer);
  }
}

void TreeContext::RemoveObserver(TreeObserver& observer) {
  observers_.erase(std::remove(observers_.begin(), observers_.end(), &observer), observers_.end());
}

void TreeContext::BeginTick(double now_s, int node_count) {
  now_s_ = now_s;
  ++tick_;
  record_ticked_ = std::any_of(observers_.begin(), observers_.end(),
                               [](const TreeObserver* o) { return o->WantsTickedNodes(); });
  if (record_ticked_) {
    ticked_flags_.assign(static_cast<std::size_t>(node_count) + 1, 0);
    ticked_uids_.clear();
  }
}

}  // namespace talon::bt
