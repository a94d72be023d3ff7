#pragma once

#include <cstring>
#include <initializer_list>
#include <memory>
#include <memory_resource>
#include <new>
#include <span>
#include <string_view>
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

  /// `count` value-initialised Ts. The arena frees the memory but runs no destructors: the
  /// owner of the span destroys its elements (std::destroy) before the arena goes.
  template <typename T>
  std::span<T> MakeArray(std::size_t count) {
    if (count == 0) return {};
    T* first = static_cast<T*>(resource_.allocate(sizeof(T) * count, alignof(T)));
    std::uninitialized_value_construct_n(first, count);
    return {first, count};
  }

  /// The concatenation of `parts`, kept for the arena's lifetime (node paths).
  std::string_view Concatenate(std::initializer_list<std::string_view> parts) {
    std::size_t size = 0;
    for (std::string_view part : parts)
      size += part.size();
    char* text = static_cast<char*>(resource_.allocate(size == 0 ? 1 : size, 1));
    std::size_t offset = 0;
    for (std::string_view part : parts) {
      // Empty parts are common (the main tree's prefix, a named node's uid suffix).
      if (part.empty()) continue;
      std::memcpy(text + offset, part.data(), part.size());
      offset += part.size();
    }
    return {text, size};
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
