#include "bt/blackboard/value_conversion.hpp"

namespace talon::bt {

bool ConvertInto(const Value& value, const TypeInfo& target, void* object, std::string& error) {
  if (value.empty()) {
    error = "the value is empty";
    return false;
  }
  const TypeInfo& source = *value.type();
  if (&source == &target) {
    target.destroy(object);
    target.copy_construct(object, value.data());
    return true;
  }
  double number = 0.0;
  if (target.from_double != nullptr && value.ToDouble(number)) {
    if (target.from_double(number, object)) return true;
    error = "the number " + value.ToText() + " does not fit a " + std::string(target.name);
    return false;
  }
  if (source.kind == ValueKind::kString && target.parse != nullptr) {
    return target.parse(*static_cast<const std::string*>(value.data()), object, error);
  }
  if (target.kind == ValueKind::kString && source.format != nullptr) {
    *static_cast<std::string*>(object) = source.format(value.data());
    return true;
  }
  error = "a " + std::string(source.name) + " cannot be read as a " + std::string(target.name);
  return false;
}

}  // namespace talon::bt
