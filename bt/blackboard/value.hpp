#pragma once

#include <string>
#include <utility>

#include "bt/blackboard/type_info.hpp"

namespace talon::bt {

/// A value of any blackboard type, stored inline when small (numbers, strings, 3-vectors)
/// so that writing and reading on the tick path does not allocate.
class Value {
 public:
  Value() = default;
  template <typename T>
  requires(!std::is_same_v<std::remove_cvref_t<T>, Value>) explicit Value(T&& value) {
    Emplace<std::remove_cvref_t<T>>(std::forward<T>(value));
  }
  Value(const Value& other);
  Value(Value&& other) noexcept;
  Value& operator=(const Value& other);
  Value& operator=(Value&& other) noexcept;
  ~Value() { Reset(); }

  bool empty() const { return type_ == nullptr; }
  const TypeInfo* type() const { return type_; }
  ValueKind kind() const { return type_ ? type_->kind : ValueKind::kOther; }

  /// The stored T, or nullptr when the value holds another type (no conversion).
  template <typename T>
  const T* TryGet() const {
    return type_ == &TypeOf<T>() ? static_cast<const T*>(data()) : nullptr;
  }

  /// Stores `value`, reusing the storage when the type is unchanged.
  template <typename T>
  void Assign(T&& value) {
    using Stored = std::remove_cvref_t<T>;
    if (type_ == &TypeOf<Stored>()) {
      *static_cast<Stored*>(data()) = std::forward<T>(value);
    } else {
      Reset();
      Emplace<Stored>(std::forward<T>(value));
    }
  }

  void Reset();

  /// A default-constructed value of `type`; empty when the type has no default constructor.
  static Value DefaultOf(const TypeInfo& type);

  /// A default-constructed value of `type`, parsed from `text`; empty with `error` set when
  /// the text does not convert.
  static Value Parse(const TypeInfo& type, std::string_view text, std::string& error);

  /// Numeric view (bool, integers, floating point, enums); false for other kinds.
  bool ToDouble(double& out) const;

  /// Text form ("" when empty; the type's name in angle brackets when it has none).
  std::string ToText() const;

  const void* data() const { return heap_ ? *reinterpret_cast<void* const*>(buffer_) : buffer_; }
  void* data() { return heap_ ? *reinterpret_cast<void**>(buffer_) : buffer_; }

 private:
  static constexpr std::size_t kInlineSize = 32;
  static constexpr std::size_t kInlineAlign = 16;

  template <typename T, typename... Args>
  void Emplace(Args&&... args) {
    if constexpr (sizeof(T) <= kInlineSize && alignof(T) <= kInlineAlign &&
                  std::is_nothrow_move_constructible_v<T>) {
      new (buffer_) T(std::forward<Args>(args)...);
      heap_ = false;
    } else {
      // Aligned allocation, matched by the aligned delete in Reset.
      void* object = ::operator new(sizeof(T), std::align_val_t(alignof(T)));
      new (object) T(std::forward<Args>(args)...);
      *reinterpret_cast<void**>(buffer_) = object;
      heap_ = true;
    }
    type_ = &TypeOf<T>();
  }
  void CopyFrom(const Value& other);
  void MoveFrom(Value& other) noexcept;

  alignas(kInlineAlign) unsigned char buffer_[kInlineSize];
  const TypeInfo* type_ = nullptr;
  bool heap_ = false;
};

}  // namespace talon::bt
