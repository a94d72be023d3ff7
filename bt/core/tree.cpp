#include "bt/core/tree.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

namespace talon::bt {

Tree::Tree() : context_(std::make_unique<TreeContext>()) {}
Tree::Tree(Tree&&) noexcept = default;
Tree& Tree::operator=(Tree&& other) noexcept {
  // A member-wise move would free the old arena before destroying the nodes and configs that
  // live in it; destruction runs in the safe order.
  if (this != &other) {
    std::destroy_at(this);
    std::construct_at(this, std::move(other));
  }
  return *this;
}
Tree::~Tree() = default;

NodeStatus Tree::TickOnce(double now_s) {
  if (!std::isfinite(now_s)) {
    throw std::invalid_argument("Tree::TickOnce: mission time is not finite");
  }
  if (ticked_once_ && now_s < context_->now_s()) {
    throw std::invalid_argument("Tree::TickOnce: mission time went backwards, from " +
                                std::to_string(context_->now_s()) + " s to " +
                                std::to_string(now_s) + " s");
  }
  ticked_once_ = true;
  context_->BeginTick(now_s, static_cast<int>(nodes_.size()));
  for (TreeObserver* observer : context_->observers()) {
    observer->OnTickStart(context_->tick(), now_s);
  }
  NodeStatus status = NodeStatus::kFailure;
  TreeNode& root_node = root();
  try {
    status = root_node.ExecuteTick();
    if (IsCompleted(status)) root_node.ResetStatus();
  } catch (const NodeRuntimeError& error) {
    RecordError(error.error());
    status = NodeStatus::kFailure;
  } catch (const std::exception& error) {
    RecordError(TickError{root_node.uid(), std::string(root_node.path()),
                          root_node.registration_id(), error.what()});
    status = NodeStatus::kFailure;
  }
  for (TreeObserver* observer : context_->observers()) {
    observer->OnTickEnd(context_->tick(), now_s, status);
  }
  return status;
}

NodeConfig& Tree::NewConfig() {
  if (configs_in_last_chunk_ == last_chunk_size_) {
    last_chunk_size_ = last_chunk_size_ == 0 ? kFirstConfigChunk : 2 * last_chunk_size_;
    config_chunks_.push_back(
        std::make_unique<NodeConfig[]>(static_cast<std::size_t>(last_chunk_size_)));
    configs_in_last_chunk_ = 0;
  }
  return config_chunks_.back()[configs_in_last_chunk_++];
}

std::shared_ptr<const std::string> Tree::EmptyText() {
  static const std::shared_ptr<const std::string> empty = std::make_shared<const std::string>();
  return empty;
}

void Tree::RecordError(TickError error) {
  for (TreeObserver* observer : context_->observers())
    observer->OnError(error, now_s());
  last_error_ = std::move(error);
  // Stop cleanly: whatever was RUNNING is halted, so no actuator is left commanded by a node
  // that will never be ticked again. A second fault while halting is not news.
  try {
    Halt();
  } catch (const std::exception&) {
    for (const auto& node : nodes_) {
      if (node->status() != NodeStatus::kIdle) node->ResetStatus();
    }
  }
}

void Tree::Halt() {
  TreeNode& root_node = root();
  if (root_node.status() == NodeStatus::kRunning) root_node.HaltNode();
  root_node.ResetStatus();
}

TreeNode* Tree::FindNode(int uid) const {
  if (uid < 1 || uid > static_cast<int>(nodes_.size())) return nullptr;
  return nodes_[static_cast<std::size_t>(uid - 1)].get();
}

TreeNode* Tree::FindNodeByPath(std::string_view path) const {
  for (const auto& node : nodes_) {
    if (node->path() == path) return node.get();
  }
  return nullptr;
}

Blackboard* Tree::FindBlackboard(std::string_view instance_path) const {
  for (const SubtreeInstance& instance : subtrees_) {
    if (instance.instance_path == instance_path) return instance.blackboard;
  }
  return nullptr;
}

}  // namespace talon::bt
