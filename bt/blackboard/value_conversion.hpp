#pragma once

#include <string>

#include "bt/blackboard/value.hpp"

namespace talon::bt {

/// Converts `value` into the existing object of type `target`:
///   - the same type is copied;
///   - numbers convert between numeric types, but a fraction never silently becomes an
///     integer and an out-of-range number never wraps;
///   - text is parsed into the target type (a string entry read by an int port);
///   - any value with a text form converts to a string.
/// Returns false with `error` set otherwise.
bool ConvertInto(const Value& value, const TypeInfo& target, void* object, std::string& error);

/// Typed form of ConvertInto. The fast path (same type) is inline.
template <typename T>
bool ConvertValue(const Value& value, T& out, std::string& error) {
  if (const T* same = value.TryGet<T>()) {
    out = *same;
    return true;
  }
  return ConvertInto(value, TypeOf<T>(), &out, error);
}

}  // namespace talon::bt
