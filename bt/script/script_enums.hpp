#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>

namespace talon::bt {

/// Scripting enum names (registered by node libraries, e.g. "RED" -> 0); looked up before
/// blackboard names, as BT.CPP does. A script compiles an enum name into a constant.
using ScriptEnums = std::map<std::string, std::int64_t, std::less<>>;

}  // namespace talon::bt
