#include "bt/script/script_operators.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

#include "bt/blackboard/text_conversion.hpp"
#include "bt/core/errors.hpp"

namespace talon::bt::script_detail {
namespace {

const char* TypeWord(const Scalar& value) {
  switch (value.type) {
    case Scalar::Type::kInteger:
      return "an integer";
    case Scalar::Type::kReal:
      return "a double";
    case Scalar::Type::kBool:
      return "a bool";
    case Scalar::Type::kString:
      break;
  }
  return "a string";
}

// BT.CPP casts to int64 and refuses fractions; so do we, and we also refuse values
// outside int64 rather than wrap them.
std::int64_t ToBitwiseInteger(const Program& program, int column, Op op, const Scalar& value) {
  if (value.type == Scalar::Type::kInteger) return value.integer;
  const double number = value.Number();
  constexpr double kLimit = 9223372036854775808.0;  // 2^63
  if (!std::isfinite(number) || std::trunc(number) != number || number < -kLimit ||
      number >= kLimit) {
    ThrowRuntime(
        program, column,
        std::string("'") + OpText(op) + "' needs integer operands, got " + NumberText(number));
  }
  return static_cast<std::int64_t>(number);
}

// BT.CPP's StringToDouble: "true"/"false", then enum names, then a number.
double StringAsNumber(const Program& program, int column, const std::string& text) {
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  if (const auto found = program.enums.find(text); found != program.enums.end()) {
    return static_cast<double>(found->second);
  }
  double number = 0.0;
  std::string error;
  if (!detail::ParseDouble(text, number, error)) {
    ThrowRuntime(program, column, "cannot compare the string '" + text + "' with a number");
  }
  return number;
}

template <typename T>
bool CompareValues(CompareOp op, const T& lhs, const T& rhs) {
  switch (op) {
    case CompareOp::kEqual:
      if constexpr (std::is_same_v<T, double>) {
        // BT.CPP's IsSame: doubles within float epsilon are equal.
        return std::abs(lhs - rhs) <= static_cast<double>(std::numeric_limits<float>::epsilon());
      } else {
        return lhs == rhs;
      }
    case CompareOp::kNotEqual:
      return !CompareValues(CompareOp::kEqual, lhs, rhs);
    case CompareOp::kLess:
      return lhs < rhs;
    case CompareOp::kLessEqual:
      return lhs <= rhs;
    case CompareOp::kGreater:
      return lhs > rhs;
    case CompareOp::kGreaterEqual:
      return lhs >= rhs;
  }
  return false;
}

}  // namespace

void ThrowRuntime(const Program& program, int column, const std::string& message) {
  std::string where = "script `" + program.code + "`";
  if (column > 0) where += " at column " + std::to_string(column);
  throw RuntimeError(where + ": " + message);
}

std::string NumberText(double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (error != std::errc()) return std::to_string(value);
  return std::string(buffer, end);
}

std::string ConcatText(const Scalar& value) {
  switch (value.type) {
    case Scalar::Type::kInteger:
      return std::to_string(value.integer);
    case Scalar::Type::kReal:
      return std::to_string(value.real);
    case Scalar::Type::kBool:
      return value.boolean ? "true" : "false";
    case Scalar::Type::kString:
      break;
  }
  return value.text();
}

bool IsTrue(const Scalar& value) {
  if (value.type == Scalar::Type::kString) return !value.text().empty();
  return value.Number() != 0.0;
}

Scalar ApplyUnary(const Program& program, int column, Op op, const Scalar& operand) {
  if (!operand.IsNumber()) {
    ThrowRuntime(program, column,
                 std::string("'") + OpText(op) + "' needs a number, got the string '" +
                     operand.text() + "'");
  }
  switch (op) {
    case Op::kNegate:
      return Scalar::Real(-operand.Number());
    case Op::kNot:
      return Scalar::Real(operand.Number() == 0.0 ? 1.0 : 0.0);
    case Op::kComplement:
      return Scalar::Real(static_cast<double>(~ToBitwiseInteger(program, column, op, operand)));
    default:
      break;
  }
  ThrowRuntime(program, column, "internal error: not a unary operator");
}

Scalar ApplyBinary(const Program& program, int column, Op op, const Scalar& lhs,
                   const Scalar& rhs) {
  if (op == Op::kConcat) return Scalar::String(ConcatText(lhs) + ConcatText(rhs));
  if (lhs.IsNumber() && rhs.IsNumber()) {
    const double l = lhs.Number();
    const double r = rhs.Number();
    switch (op) {
      case Op::kAdd:
        return Scalar::Real(l + r);
      case Op::kSubtract:
        return Scalar::Real(l - r);
      case Op::kMultiply:
        return Scalar::Real(l * r);
      case Op::kDivide:
        return Scalar::Real(l / r);
      case Op::kBitAnd:
        return Scalar::Real(static_cast<double>(ToBitwiseInteger(program, column, op, lhs) &
                                                ToBitwiseInteger(program, column, op, rhs)));
      case Op::kBitOr:
        return Scalar::Real(static_cast<double>(ToBitwiseInteger(program, column, op, lhs) |
                                                ToBitwiseInteger(program, column, op, rhs)));
      case Op::kBitXor:
        return Scalar::Real(static_cast<double>(ToBitwiseInteger(program, column, op, lhs) ^
                                                ToBitwiseInteger(program, column, op, rhs)));
      case Op::kAnd:
        return Scalar::Real(l != 0.0 && r != 0.0 ? 1.0 : 0.0);
      case Op::kOr:
        return Scalar::Real(l != 0.0 || r != 0.0 ? 1.0 : 0.0);
      default:
        ThrowRuntime(program, column, "internal error: not a binary operator");
    }
  }
  if (op == Op::kAdd && !lhs.IsNumber() && !rhs.IsNumber()) {
    return Scalar::String(lhs.text() + rhs.text());
  }
  const bool mixed = lhs.IsNumber() != rhs.IsNumber();
  std::string message =
      std::string("'") + OpText(op) + "' cannot take " + TypeWord(lhs) + " and " + TypeWord(rhs);
  if (op == Op::kAdd && mixed) message += "; use '..' to join text";
  ThrowRuntime(program, column, message);
}

bool Compare(const Program& program, int column, CompareOp op, const Scalar& lhs,
             const Scalar& rhs) {
  if (lhs.IsNumber() && rhs.IsNumber()) return CompareValues(op, lhs.Number(), rhs.Number());
  if (!lhs.IsNumber() && !rhs.IsNumber()) return CompareValues(op, lhs.text(), rhs.text());
  const double l = lhs.IsNumber() ? lhs.Number() : StringAsNumber(program, column, lhs.text());
  const double r = rhs.IsNumber() ? rhs.Number() : StringAsNumber(program, column, rhs.text());
  return CompareValues(op, l, r);
}

const char* OpText(Op op) {
  switch (op) {
    case Op::kNegate:
    case Op::kSubtract:
      return "-";
    case Op::kNot:
      return "!";
    case Op::kComplement:
      return "~";
    case Op::kAdd:
      return "+";
    case Op::kMultiply:
      return "*";
    case Op::kDivide:
      return "/";
    case Op::kConcat:
      return "..";
    case Op::kBitAnd:
      return "&";
    case Op::kBitOr:
      return "|";
    case Op::kBitXor:
      return "^";
    case Op::kAnd:
      return "&&";
    case Op::kOr:
      return "||";
    case Op::kTernary:
      return "?";
    case Op::kLiteral:
    case Op::kRead:
    case Op::kAssign:
    case Op::kCompare:
      break;
  }
  return "?";
}

const char* AssignOpText(AssignOp op) {
  switch (op) {
    case AssignOp::kCreate:
      return ":=";
    case AssignOp::kExisting:
      return "=";
    case AssignOp::kAdd:
      return "+=";
    case AssignOp::kSubtract:
      return "-=";
    case AssignOp::kMultiply:
      return "*=";
    case AssignOp::kDivide:
      return "/=";
  }
  return "?";
}

const char* CompareOpText(CompareOp op) {
  switch (op) {
    case CompareOp::kEqual:
      return "==";
    case CompareOp::kNotEqual:
      return "!=";
    case CompareOp::kLess:
      return "<";
    case CompareOp::kLessEqual:
      return "<=";
    case CompareOp::kGreater:
      return ">";
    case CompareOp::kGreaterEqual:
      return ">=";
  }
  return "?";
}

}  // namespace talon::bt::script_detail
