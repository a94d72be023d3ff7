#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bt/blackboard/blackboard.hpp"
#include "bt/script/script_enums.hpp"

// Internal to bt/script: the compiled form of a script, shared by every copy of a Script.
namespace talon::bt::script_detail {

/// Empty text, for Scalar::text() of numbers.
inline const std::string kNoText;

/// A value while a script runs. Text lives behind a pointer that numbers leave null, so
/// numeric values are cheap to create, move and drop, and never touch the heap.
struct Scalar {
  enum class Type : std::uint8_t { kInteger, kReal, kBool, kString };

  Scalar() = default;
  Scalar(Scalar&&) noexcept = default;
  Scalar& operator=(Scalar&&) noexcept = default;
  Scalar(const Scalar& other)
      : type(other.type),
        boolean(other.boolean),
        integer(other.integer),
        real(other.real),
        string(other.string ? std::make_unique<std::string>(*other.string) : nullptr),
        borrowed(other.borrowed) {}
  Scalar& operator=(const Scalar& other) {
    if (this != &other) *this = Scalar(other);
    return *this;
  }

  static Scalar Integer(std::int64_t value) {
    Scalar scalar;
    scalar.integer = value;
    return scalar;
  }
  static Scalar Real(double value) {
    Scalar scalar;
    scalar.type = Type::kReal;
    scalar.real = value;
    return scalar;
  }
  static Scalar Bool(bool value) {
    Scalar scalar;
    scalar.type = Type::kBool;
    scalar.boolean = value;
    return scalar;
  }
  static Scalar String(std::string value) {
    Scalar scalar;
    scalar.type = Type::kString;
    scalar.string = std::make_unique<std::string>(std::move(value));
    return scalar;
  }

  /// A string value that refers to text owned elsewhere (a blackboard entry, a literal of the
  /// program) for the length of one evaluation, so reading and comparing strings allocates
  /// nothing.
  static Scalar Borrow(const std::string& text) {
    Scalar scalar;
    scalar.type = Type::kString;
    scalar.borrowed = &text;
    return scalar;
  }

  bool IsNumber() const { return type != Type::kString; }
  /// Numeric view: integers and reals as they are, bools as 1 and 0.
  double Number() const {
    switch (type) {
      case Type::kInteger:
        return static_cast<double>(integer);
      case Type::kReal:
        return real;
      case Type::kBool:
        return boolean ? 1.0 : 0.0;
      case Type::kString:
        break;
    }
    return 0.0;
  }
  /// The text of a string value; empty for numbers.
  const std::string& text() const { return string ? *string : (borrowed ? *borrowed : kNoText); }
  /// Moves the text out (a string value is used up by storing it); copies borrowed text.
  std::string TakeText() {
    if (string) return std::move(*string);
    return borrowed ? *borrowed : std::string();
  }

  Type type = Type::kInteger;
  bool boolean = false;
  std::int64_t integer = 0;
  double real = 0.0;
  std::unique_ptr<std::string> string;
  const std::string* borrowed = nullptr;
};

enum class Op : std::uint8_t {
  kLiteral,     // `literal`
  kRead,        // `entry`, named `text`
  kAssign,      // `entry` (named `text`) `assign_op` `rhs`
  kNegate,      // -lhs
  kNot,         // !lhs
  kComplement,  // ~lhs
  kAdd,
  kSubtract,
  kMultiply,
  kDivide,
  kConcat,
  kBitAnd,
  kBitOr,
  kBitXor,
  kAnd,
  kOr,
  kCompare,  // lhs, then links [link_begin, link_begin + link_count)
  kTernary,  // lhs ? rhs : third
};

enum class AssignOp : std::uint8_t { kCreate, kExisting, kAdd, kSubtract, kMultiply, kDivide };

enum class CompareOp : std::uint8_t {
  kEqual,
  kNotEqual,
  kLess,
  kLessEqual,
  kGreater,
  kGreaterEqual
};

/// One step of a comparison chain: `... op operand`.
struct CompareLink {
  CompareOp op = CompareOp::kEqual;
  std::int32_t operand = -1;
  /// 1-based column of the operator, for messages.
  std::int32_t column = 0;
};

/// One node of the expression tree; children are indices into Program::nodes.
struct Node {
  Op op = Op::kLiteral;
  AssignOp assign_op = AssignOp::kCreate;
  std::int32_t lhs = -1;
  std::int32_t rhs = -1;
  std::int32_t third = -1;
  std::int32_t link_begin = 0;
  std::int32_t link_count = 0;
  /// 1-based column of the node's operator or name, for messages.
  std::int32_t column = 0;
  Entry* entry = nullptr;
  /// The blackboard name as written in the script (kRead, kAssign).
  std::string text;
  Scalar literal;
};

struct Program {
  std::string code;
  std::vector<Node> nodes;
  std::vector<CompareLink> links;
  /// Root node of each statement, in order.
  std::vector<std::int32_t> statements;
  /// Kept for comparing a string with a number, where BT.CPP reads enum names in strings.
  ScriptEnums enums;
};

/// Text of an operator, for messages ("+", ":=", "<=").
const char* OpText(Op op);
const char* AssignOpText(AssignOp op);
const char* CompareOpText(CompareOp op);

}  // namespace talon::bt::script_detail
