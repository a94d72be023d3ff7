#include "bt/script/script_syntax_error.hpp"

#include <utility>

namespace talon::bt {

ScriptSyntaxError::ScriptSyntaxError(int column, std::string message)
    : std::runtime_error("column " + std::to_string(column) + ": " + message),
      column_(column),
      detail_(std::move(message)) {}

}  // namespace talon::bt
