#pragma once

#include <memory>
#include <memory_resource>
#include <new>
#include <utility>

namespace talon::bt {

class TreeNode;

/// Memory for the nodes of one tree, taken in large blocks and released all at once with the
/// tree: building a 200-node tree otherwise spends a third of its time in malloc and free.
class NodeArena {
 public:
  template <typename T, typename... Args>
  T* Make(Args&&... args) {
    void* memory = resource_.allocate(sizeof(T), alignof(T));
    return new (memory) T(std::forward<Args>(args)...);
  }

 private:
  std::pmr::monotonic_buffer_resource resource_{16 * 1024};
};

/// Destroys a node without freeing its memory, which belongs to the tree's arena.
struct NodeDestroyer {
  void operator()(TreeNode* node) const noexcept;
};

using NodePtr = std::unique_ptr<TreeNode, NodeDestroyer>;

}  // namespace talon::bt
