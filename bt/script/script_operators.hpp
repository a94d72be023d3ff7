#pragma once

#include <string>

#include "bt/script/script_program.hpp"

// Internal to bt/script: what each operator does to values, by BT.CPP's rules.
namespace talon::bt::script_detail {

/// Throws RuntimeError "script `code` at column N: message" (no column when `column` is 0).
[[noreturn]] void ThrowRuntime(const Program& program, int column, const std::string& message);

/// `column` (1-based, of the operator) only goes into error messages.
///
/// `- ! ~`: numbers only; the result is a double.
Scalar ApplyUnary(const Program& program, int column, Op op, const Scalar& operand);

/// `+ - * / .. & | ^ && ||`. Numbers give doubles; `+` joins two strings; `..` joins
/// anything with its text; bitwise operators need integral operands.
Scalar ApplyBinary(const Program& program, int column, Op op, const Scalar& lhs, const Scalar& rhs);

/// One comparison. Numbers compare as doubles (`==` within float epsilon), strings
/// lexicographically; a string compared with a number is read as a number.
bool Compare(const Program& program, int column, CompareOp op, const Scalar& lhs,
             const Scalar& rhs);

/// Ternary and condition truth: numbers when non-zero, strings when non-empty.
bool IsTrue(const Scalar& value);

/// How `..` writes a value: integers plainly, doubles with 6 decimals (std::to_string, as
/// BT.CPP), bools as true/false.
std::string ConcatText(const Scalar& value);

/// Shortest text that reads back to `value`, for messages.
std::string NumberText(double value);

}  // namespace talon::bt::script_detail
