#include "bt/blackboard/value.hpp"

namespace talon::bt {

Value::Value(const Value& other) {
  CopyFrom(other);
}

Value::Value(Value&& other) noexcept {
  MoveFrom(other);
}

Value& Value::operator=(const Value& other) {
  if (this == &other) return *this;
  // Same type: assign in place, so a string keeps its buffer and nothing is allocated.
  if (type_ != nullptr && type_ == other.type_) {
    type_->copy_assign(data(), other.data());
    return *this;
  }
  Reset();
  CopyFrom(other);
  return *this;
}

Value& Value::operator=(Value&& other) noexcept {
  if (this != &other) {
    Reset();
    MoveFrom(other);
  }
  return *this;
}

void Value::Reset() {
  if (type_ == nullptr) return;
  if (heap_) {
    void* object = *reinterpret_cast<void**>(buffer_);
    type_->destroy(object);
    ::operator delete(object, std::align_val_t(type_->align));
  } else {
    type_->destroy(buffer_);
  }
  type_ = nullptr;
  heap_ = false;
}

namespace {

// Heap objects are released in Reset with the aligned operator delete.
void* AllocateFor(const TypeInfo& type) {
  return ::operator new(type.size, std::align_val_t(type.align));
}

bool FitsInline(const TypeInfo& type, std::size_t size, std::size_t align) {
  return type.size <= size && type.align <= align;
}

}  // namespace

void Value::CopyFrom(const Value& other) {
  if (other.type_ == nullptr) return;
  if (other.heap_) {
    void* object = AllocateFor(*other.type_);
    other.type_->copy_construct(object, other.data());
    *reinterpret_cast<void**>(buffer_) = object;
  } else {
    other.type_->copy_construct(buffer_, other.buffer_);
  }
  heap_ = other.heap_;
  type_ = other.type_;
}

void Value::MoveFrom(Value& other) noexcept {
  if (other.type_ == nullptr) return;
  if (other.heap_) {
    *reinterpret_cast<void**>(buffer_) = *reinterpret_cast<void**>(other.buffer_);
    other.heap_ = false;
    heap_ = true;
  } else {
    other.type_->move_construct(buffer_, other.buffer_);
    other.type_->destroy(other.buffer_);
    heap_ = false;
  }
  type_ = other.type_;
  other.type_ = nullptr;
}

Value Value::DefaultOf(const TypeInfo& type) {
  Value value;
  if (type.default_construct == nullptr) return value;
  const bool inline_storage = FitsInline(type, kInlineSize, kInlineAlign);
  void* object = inline_storage ? static_cast<void*>(value.buffer_) : AllocateFor(type);
  type.default_construct(object);
  if (!inline_storage) *reinterpret_cast<void**>(value.buffer_) = object;
  value.heap_ = !inline_storage;
  value.type_ = &type;
  return value;
}

Value Value::Parse(const TypeInfo& type, std::string_view text, std::string& error) {
  if (type.parse == nullptr || type.default_construct == nullptr) {
    error = "type '" + std::string(type.name) + "' cannot be given as text";
    return Value();
  }
  Value value = DefaultOf(type);
  if (!type.parse(text, value.data(), error)) value.Reset();
  return value;
}

bool Value::ToDouble(double& out) const {
  return type_ != nullptr && type_->to_double != nullptr && type_->to_double(data(), out);
}

std::string Value::ToText() const {
  if (type_ == nullptr) return {};
  if (type_->format == nullptr) {
    // Appended piecewise: g++ 12 warns falsely (-Wrestrict) on "<" + std::string(...).
    std::string text("<");
    text.append(type_->name);
    text.push_back('>');
    return text;
  }
  return type_->format(data());
}

}  // namespace talon::bt
