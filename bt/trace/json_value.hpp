#pragma once

#include <nlohmann/json.hpp>

#include "bt/blackboard/blackboard.hpp"
#include "bt/core/tree.hpp"

namespace talon::bt {

/// A blackboard value as typed JSON: integers as JSON integers, floating point with a
/// fraction or exponent, strings, booleans; other types by their text form, or null.
nlohmann::json ValueToJson(const Value& value);

/// The entry named "key" (main tree) or "instance/key" (a SubTree instance's scope) as JSON;
/// null when there is no such entry or it was never written.
nlohmann::json BlackboardEntryToJson(const Tree& tree, std::string_view qualified_key);

}  // namespace talon::bt
