#pragma once

#include <cstdint>

#include "bt/script/script_program.hpp"

// Internal to bt/script: walks a compiled program.
namespace talon::bt::script_detail {

/// The value of node `index`, writing the blackboard for assignments. Throws RuntimeError.
Scalar Evaluate(const Program& program, std::int32_t index);

/// A script value as a blackboard Value: int64, double, bool or std::string.
Value ToValue(Scalar&& value);

}  // namespace talon::bt::script_detail
