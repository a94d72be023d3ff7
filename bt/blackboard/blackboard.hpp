#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "bt/blackboard/entry.hpp"

namespace talon::bt {

/// One scope of typed entries: the main tree has one, each SubTree instance another.
/// A key reaches the parent scope through an explicit remap (`port="{parent_key}"`) or,
/// with auto-remapping, for every key that does not start with '_'; `@key` names the
/// root scope. A tree and its blackboards are used from one thread.
class Blackboard {
 public:
  /// A root scope when `parent` is null.
  static std::shared_ptr<Blackboard> Create(std::shared_ptr<Blackboard> parent = nullptr,
                                            std::string instance_path = "");

  /// The entry that `key` names from this scope, created in the scope that owns it when
  /// missing. Used while loading; never on the tick path.
  Entry& Resolve(std::string_view key);
  /// Like Resolve, but nullptr instead of creating.
  Entry* Find(std::string_view key);
  const Entry* Find(std::string_view key) const;

  /// `internal_key` in this scope names `parent_key` in the parent scope.
  void AddRemap(std::string internal_key, std::string parent_key);
  void EnableAutoRemap(bool enabled) { auto_remap_ = enabled; }
  bool auto_remap() const { return auto_remap_; }

  /// Convenience for seeding and inspecting values by name, off the tick path.
  template <typename T>
  void Set(std::string_view key, T&& value) {
    Resolve(key).Set(std::forward<T>(value));
  }
  template <typename T>
  std::optional<T> Get(std::string_view key) const {
    const Entry* entry = Find(key);
    T out{};
    std::string error;
    if (entry == nullptr || !entry->Get(out, error)) return std::nullopt;
    return out;
  }

  Blackboard* parent() const { return parent_.get(); }
  Blackboard& root() { return *root_; }
  /// "" for the main tree, the SubTree's path ("phase00", "outer/inner") otherwise.
  const std::string& instance_path() const { return instance_path_; }
  /// Keys owned by this scope, sorted.
  std::vector<std::string> LocalKeys() const;

  /// Where writes are recorded; set on the root, seen by every scope.
  void SetWriteLog(WriteLog* log) { root_->write_log_ = log; }
  WriteLog* write_log() const { return root_->write_log_; }

 private:
  Blackboard(std::shared_ptr<Blackboard> parent, std::string instance_path);

  struct StringHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view text) const {
      return std::hash<std::string_view>{}(text);
    }
  };
  template <typename V>
  using StringMap = std::unordered_map<std::string, V, StringHash, std::equal_to<>>;

  /// Entries live in the map's nodes, which never move: one allocation per key.
  StringMap<Entry> entries_;
  /// A SubTree remaps a handful of ports: a short list beats a hash map (no buckets to allocate).
  struct Remap {
    std::string internal_key;
    std::string parent_key;
  };
  const Remap* FindRemap(std::string_view key) const {
    for (const Remap& remap : remaps_) {
      if (remap.internal_key == key) return &remap;
    }
    return nullptr;
  }
  std::vector<Remap> remaps_;
  std::shared_ptr<Blackboard> parent_;
  Blackboard* root_ = nullptr;
  WriteLog* write_log_ = nullptr;
  std::string instance_path_;
  bool auto_remap_ = false;
};

inline void Entry::MarkWritten() {
  ++version_;
  if (WriteLog* log = owner_->write_log()) log->Record(*this);
}

}  // namespace talon::bt
