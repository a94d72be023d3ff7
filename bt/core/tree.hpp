#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bt/core/node_manifest.hpp"
#include "bt/core/tree_node.hpp"

namespace talon::bt {

/// One SubTree instance of a loaded tree: its path ("" for the main tree) and its tree ID.
struct SubtreeInstance {
  std::string instance_path;
  std::string tree_id;
  Blackboard* blackboard = nullptr;
};

/// A loaded, ready-to-tick tree: its nodes in uid order, its blackboards, its observers.
/// Built by TreeLoader. Ticks run on the mission clock the caller passes in.
class Tree {
 public:
  Tree();
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;
  ~Tree();

  /// Ticks the root once at mission time `now_s` (BehaviorTree.CPP's tickExactlyOnce): a
  /// completed root is reset to IDLE afterwards. A run-time fault in any node halts the tree,
  /// is reported to the observers and kept in last_error(), and the tick returns FAILURE.
  /// Throws std::invalid_argument when `now_s` is not finite or goes backwards.
  NodeStatus TickOnce(double now_s);

  /// Halts every RUNNING node and resets the tree to IDLE.
  void Halt();

  TreeNode& root() const { return *nodes_.front(); }
  /// Nodes by uid: nodes()[uid - 1].
  const std::vector<NodePtr>& nodes() const { return nodes_; }
  TreeNode* FindNode(int uid) const;
  TreeNode* FindNodeByPath(std::string_view path) const;

  Blackboard& root_blackboard() const { return *subtrees_.front().blackboard; }
  std::shared_ptr<Blackboard> root_blackboard_ptr() const { return scopes_.front(); }
  const std::vector<SubtreeInstance>& subtrees() const { return subtrees_; }
  /// The blackboard of a SubTree instance by its path; nullptr if there is none.
  Blackboard* FindBlackboard(std::string_view instance_path) const;

  void AddObserver(TreeObserver& observer) { context_->AddObserver(observer); }
  /// Lends the leaves a service (see TreeContext::Provide).
  template <typename Service>
  void Provide(Service* service) {
    context_->Provide(service);
  }
  void RemoveObserver(TreeObserver& observer) { context_->RemoveObserver(observer); }

  const std::optional<TickError>& last_error() const { return last_error_; }
  std::int64_t tick_count() const { return context_->tick(); }
  double now_s() const { return context_->now_s(); }
  /// Nodes the last tick visited, each once, in order; filled while an observer wants it.
  const std::vector<int>& ticked_uids() const { return context_->ticked_uids(); }

  const std::string& main_tree_id() const { return main_tree_id_; }
  /// The XML of the file the tree was loaded from (for the trace's header).
  const std::string& source_xml() const { return *source_xml_; }
  const std::string& source_file() const { return source_file_; }

 private:
  friend class TreeBuilder;

  void RecordError(TickError error);
  /// One empty text shared by every tree not loaded from XML, instead of one allocation each.
  static std::shared_ptr<const std::string> EmptyText();

  std::unique_ptr<TreeContext> context_;
  /// Types known only from the file's TreeNodesModel; the file's document does not outlive
  /// the load, so the tree keeps its own copies. Factory types must outlive the tree.
  std::vector<std::unique_ptr<NodeManifest>> model_manifests_;
  /// Declared before nodes_, so it is destroyed after them.
  std::unique_ptr<NodeArena> arena_ = std::make_unique<NodeArena>();
  /// Node configs in chunks, the first of kFirstConfigChunk, each next one twice as large:
  /// stable addresses, a handful of allocations whatever the tree's size.
  static constexpr int kFirstConfigChunk = 16;
  NodeConfig& NewConfig();
  std::vector<std::unique_ptr<NodeConfig[]>> config_chunks_;
  int last_chunk_size_ = 0;
  int configs_in_last_chunk_ = 0;
  std::vector<NodePtr> nodes_;
  std::vector<std::shared_ptr<Blackboard>> scopes_;
  std::vector<SubtreeInstance> subtrees_;
  std::optional<TickError> last_error_;
  std::string main_tree_id_;
  std::shared_ptr<const std::string> source_xml_ = EmptyText();
  std::string source_file_;
  bool ticked_once_ = false;
};

}  // namespace talon::bt
