#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bt/blackboard/value.hpp"
#include "bt/blackboard/value_conversion.hpp"

namespace talon::bt {

class Blackboard;
class Entry;

/// Collects the entries written since the last Drain, each once, in first-write order.
/// The trace writer uses it to record a tick's blackboard writes.
class WriteLog {
 public:
  void Record(Entry& entry);
  /// The entries written since the last call; clears the log.
  const std::vector<Entry*>& Drain();

 private:
  std::vector<Entry*> written_;
  std::vector<Entry*> drained_;
};

/// One key of one blackboard scope. Ports and scripts hold pointers to entries, resolved
/// while loading, so the tick path never looks up a string.
class Entry {
 public:
  Entry(std::string key, Blackboard& owner) : key_(std::move(key)), owner_(&owner) {}
  Entry(const Entry&) = delete;
  Entry& operator=(const Entry&) = delete;

  const std::string& key() const { return key_; }
  Blackboard& owner() const { return *owner_; }

  /// The type of the first typed, non-string port bound to this key, which scripts and
  /// SetBlackboard convert into; nullptr while any type is allowed. Whether the ports agree
  /// is the loader's check (xml/blackboard_type_check.hpp).
  const TypeInfo* declared_type() const { return declared_type_; }
  void Declare(const TypeInfo& type) { declared_type_ = &type; }

  bool has_value() const { return !value_.empty(); }
  const Value& value() const { return value_; }
  /// Counts writes, so a reader can tell a fresh value from a stale one.
  std::uint64_t version() const { return version_; }

  template <typename T>
  void Set(T&& value) {
    value_.Assign(std::forward<T>(value));
    MarkWritten();
  }
  void SetValue(Value&& value) {
    value_ = std::move(value);
    MarkWritten();
  }
  /// Copies `value` in, in place when the type is unchanged (no allocation for strings that fit
  /// the entry's buffer).
  void SetValue(const Value& value) {
    value_ = value;
    MarkWritten();
  }
  /// Direct access for in-place updates; call MarkWritten afterwards.
  Value& mutable_value() { return value_; }
  void MarkWritten();
  void Clear() {
    value_.Reset();
    MarkWritten();
  }

  /// Reads the value as T (see ConvertValue); false with `error` set when it is empty or
  /// does not convert.
  template <typename T>
  bool Get(T& out, std::string& error) const {
    if (const T* same = value_.TryGet<T>()) {
      out = *same;
      return true;
    }
    return GetSlow(TypeOf<T>(), &out, error);
  }

 private:
  friend class WriteLog;
  bool GetSlow(const TypeInfo& type, void* out, std::string& error) const;

  Value value_;
  std::string key_;
  Blackboard* owner_ = nullptr;
  const TypeInfo* declared_type_ = nullptr;
  std::uint64_t version_ = 0;
  bool in_write_log_ = false;
};

}  // namespace talon::bt
