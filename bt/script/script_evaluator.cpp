#include "bt/script/script_evaluator.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "bt/core/errors.hpp"
#include "bt/script/script_operators.hpp"

namespace talon::bt::script_detail {
namespace {

std::string Quoted(const std::string& name) {
  std::string quoted(1, '\'');
  quoted.append(name);
  quoted.push_back('\'');
  return quoted;
}

// "; did you mean 'count'?" when a written key of the same scope is a likely typo. Only
// on the error path, so the string work costs nothing while the script runs well.
std::string SuggestWrittenKey(const Entry& missing) {
  Blackboard& scope = missing.owner();
  std::vector<std::string> written;
  for (std::string& key : scope.LocalKeys()) {
    const Entry* entry = scope.Find(key);
    if (entry != nullptr && entry->has_value()) written.push_back(std::move(key));
  }
  const std::string nearest = NearestName(missing.key(), written);
  return nearest.empty() ? std::string() : "; did you mean " + Quoted(nearest) + "?";
}

Scalar Read(const Program& program, const Node& node) {
  const Value& value = node.entry->value();
  if (value.empty()) {
    ThrowRuntime(program, node.column,
                 "blackboard entry " + Quoted(node.text) + " was never written" +
                     SuggestWrittenKey(*node.entry));
  }
  double number = 0.0;
  switch (value.kind()) {
    case ValueKind::kBool:
      return Scalar::Bool(*value.TryGet<bool>());
    case ValueKind::kInteger:
      if (const auto* wide = value.TryGet<std::int64_t>()) return Scalar::Integer(*wide);
      value.ToDouble(number);
      // A uint64 beyond int64 stays a number rather than wrapping.
      if (number < -9223372036854775808.0 || number >= 9223372036854775808.0) {
        return Scalar::Real(number);
      }
      return Scalar::Integer(static_cast<std::int64_t>(number));
    case ValueKind::kReal:
      value.ToDouble(number);
      return Scalar::Real(number);
    case ValueKind::kString:
      return Scalar::Borrow(*value.TryGet<std::string>());
    case ValueKind::kOther:
      break;
  }
  ThrowRuntime(program, node.column,
               "blackboard entry " + Quoted(node.text) + " holds a " +
                   std::string(value.type()->name) +
                   ", which a script cannot read (only numbers, bools and strings)");
}

// Why `number` does not fit `type`, in BT.CPP's words where it has them.
std::string FitError(double number, const TypeInfo& type) {
  if (type.kind == ValueKind::kInteger &&
      (!std::isfinite(number) || std::trunc(number) != number)) {
    return "Invalid floating point to integer conversion";
  }
  return "the number is out of range for " + std::string(type.name);
}

[[noreturn]] void ThrowStore(const Program& program, const Node& node, const Scalar& value,
                             const TypeInfo& type, const std::string& why) {
  const std::string shown =
      value.IsNumber() ? NumberText(value.Number()) : "the string '" + value.text() + "'";
  ThrowRuntime(program, node.column,
               "cannot store " + shown + " in blackboard entry " + Quoted(node.text) + " of type " +
                   std::string(type.name) + ": " + why);
}

// The entry holds a value: the result takes that value's type, as BT.CPP's copyInto does.
void StoreConverted(const Program& program, const Node& node, Scalar&& value) {
  Entry& entry = *node.entry;
  const TypeInfo& type = *entry.value().type();
  Value& stored = entry.mutable_value();
  if (value.IsNumber()) {
    if (value.type == Scalar::Type::kInteger && stored.TryGet<std::int64_t>() != nullptr) {
      stored.Assign(value.integer);  // exact, also beyond 2^53
    } else if (value.type == Scalar::Type::kBool && stored.TryGet<bool>() != nullptr) {
      stored.Assign(value.boolean);
    } else if (type.kind == ValueKind::kString || type.from_double == nullptr) {
      ThrowStore(program, node, value, type,
                 "a number does not convert to " + std::string(type.name));
    } else if (!type.from_double(value.Number(), stored.data())) {
      ThrowStore(program, node, value, type, FitError(value.Number(), type));
    }
    entry.MarkWritten();
    return;
  }
  if (type.kind == ValueKind::kString) {
    entry.Set(value.TakeText());
    return;
  }
  // A string into another type goes through the type's text form, as BT.CPP's converter.
  std::string error;
  Value parsed = Value::Parse(type, value.text(), error);
  if (parsed.empty()) ThrowStore(program, node, value, type, error);
  entry.SetValue(std::move(parsed));
}

// The entry has no value yet but a typed port declared its type: convert into that type.
void StoreDeclared(const Program& program, const Node& node, Scalar&& value) {
  Entry& entry = *node.entry;
  const TypeInfo& type = *entry.declared_type();
  std::string error;
  if (!value.IsNumber()) {
    Value parsed = Value::Parse(type, value.text(), error);
    if (parsed.empty()) ThrowStore(program, node, value, type, error);
    entry.SetValue(std::move(parsed));
    return;
  }
  Value natural = ToValue(Scalar(value));
  if (natural.type() == &type) {
    entry.SetValue(std::move(natural));
    return;
  }
  if (type.kind == ValueKind::kString) {
    entry.Set(natural.ToText());
    return;
  }
  if (type.from_double == nullptr) {
    ThrowStore(program, node, value, type,
               "a number does not convert to " + std::string(type.name));
  }
  const double number = value.Number();
  // Value has no "default of type" constructor, so seed one from text and convert into it.
  const bool integral =
      std::isfinite(number) && std::trunc(number) == number && std::abs(number) < 9.0e15;
  Value seeded = Value::Parse(
      type, integral ? std::to_string(static_cast<std::int64_t>(number)) : std::string("0"), error);
  if (seeded.empty() || !type.from_double(number, seeded.data())) {
    ThrowStore(program, node, value, type, FitError(number, type));
  }
  entry.SetValue(std::move(seeded));
}

void StoreNatural(Entry& entry, Scalar&& value) {
  switch (value.type) {
    case Scalar::Type::kInteger:
      entry.Set(value.integer);
      return;
    case Scalar::Type::kReal:
      entry.Set(value.real);
      return;
    case Scalar::Type::kBool:
      entry.Set(value.boolean);
      return;
    case Scalar::Type::kString:
      entry.Set(value.TakeText());
      return;
  }
}

Op CompoundOp(AssignOp op) {
  switch (op) {
    case AssignOp::kAdd:
      return Op::kAdd;
    case AssignOp::kSubtract:
      return Op::kSubtract;
    case AssignOp::kMultiply:
      return Op::kMultiply;
    case AssignOp::kDivide:
      return Op::kDivide;
    case AssignOp::kCreate:
    case AssignOp::kExisting:
      break;
  }
  return Op::kAdd;
}

Scalar Assign(const Program& program, const Node& node) {
  Entry& entry = *node.entry;
  const bool exists = entry.has_value() || entry.declared_type() != nullptr;
  if (node.assign_op == AssignOp::kExisting && !exists) {
    // Checked before the right side runs, as BT.CPP does.
    ThrowRuntime(
        program, node.column,
        "blackboard entry " + Quoted(node.text) + " does not exist yet; use ':=' to create it");
  }
  Scalar value = Evaluate(program, node.rhs);
  if (node.assign_op != AssignOp::kCreate && node.assign_op != AssignOp::kExisting) {
    if (!entry.has_value()) {
      ThrowRuntime(program, node.column,
                   "blackboard entry " + Quoted(node.text) + " was never written, so '" +
                       AssignOpText(node.assign_op) + "' has nothing to update");
    }
    value =
        ApplyBinary(program, node.column, CompoundOp(node.assign_op), Read(program, node), value);
  }
  if (entry.has_value()) {
    StoreConverted(program, node, std::move(value));
  } else if (entry.declared_type() != nullptr) {
    StoreDeclared(program, node, std::move(value));
  } else {
    StoreNatural(entry, std::move(value));
  }
  // A text assigned into a non-scalar entry (a vector from '1;2;3') stays the value;
  // otherwise, like BT.CPP, an assignment's value is what the entry now holds. Only the
  // string-entry paths moved from `value`, and those are readable.
  if (entry.value().kind() == ValueKind::kOther) return value;
  return Read(program, node);
}

Scalar CompareChain(const Program& program, const Node& node) {
  Scalar lhs = Evaluate(program, node.lhs);
  for (std::int32_t i = 0; i < node.link_count; ++i) {
    const CompareLink& link = program.links[node.link_begin + i];
    Scalar rhs = Evaluate(program, link.operand);
    // BT.CPP stops at the first false link: `a < b < c` is `a < b && b < c`.
    if (!Compare(program, link.column, link.op, lhs, rhs)) return Scalar::Real(0.0);
    lhs = std::move(rhs);
  }
  return Scalar::Real(1.0);
}

}  // namespace

Scalar Evaluate(const Program& program, std::int32_t index) {
  const Node& node = program.nodes[index];
  switch (node.op) {
    case Op::kLiteral:
      if (node.literal.type == Scalar::Type::kString) return Scalar::Borrow(node.literal.text());
      return node.literal;
    case Op::kRead:
      return Read(program, node);
    case Op::kAssign:
      return Assign(program, node);
    case Op::kNegate:
    case Op::kNot:
    case Op::kComplement:
      return ApplyUnary(program, node.column, node.op, Evaluate(program, node.lhs));
    case Op::kCompare:
      return CompareChain(program, node);
    case Op::kTernary:
      return IsTrue(Evaluate(program, node.lhs)) ? Evaluate(program, node.rhs)
                                                 : Evaluate(program, node.third);
    case Op::kAdd:
    case Op::kSubtract:
    case Op::kMultiply:
    case Op::kDivide:
    case Op::kConcat:
    case Op::kBitAnd:
    case Op::kBitOr:
    case Op::kBitXor:
    case Op::kAnd:
    case Op::kOr:
      break;
  }
  // Both sides always run: BT.CPP's `&&` and `||` do not short-circuit.
  const Scalar lhs = Evaluate(program, node.lhs);
  const Scalar rhs = Evaluate(program, node.rhs);
  return ApplyBinary(program, node.column, node.op, lhs, rhs);
}

Value ToValue(Scalar&& value) {
  switch (value.type) {
    case Scalar::Type::kInteger:
      return Value(value.integer);
    case Scalar::Type::kReal:
      return Value(value.real);
    case Scalar::Type::kBool:
      return Value(value.boolean);
    case Scalar::Type::kString:
      break;
  }
  return Value(value.TakeText());
}

}  // namespace talon::bt::script_detail
