#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace talon::control::detail {

/// __FILE__ from the repository root ("control/safety/geofence.cpp"), so messages read the
/// same on every machine.
constexpr const char* RepoRelativeFile(const char* path) {
  const char* from = path;
  for (const char* p = path; *p != '\0'; ++p) {
    if (std::string_view(p).starts_with("control/")) from = p;
  }
  return from;
}

}  // namespace talon::control::detail

/// Throws std::invalid_argument naming file:line, the failed condition and what was expected.
/// Used for degenerate parameters and broken invariants (NaN state, dt <= 0): the library
/// never catches, so the runner reports the first failure with its place.
#define TALON_CONTROL_REQUIRE(condition, message)                                                  \
  do {                                                                                             \
    if (!(condition)) {                                                                            \
      std::ostringstream talon_control_require_stream_;                                            \
      talon_control_require_stream_ << ::talon::control::detail::RepoRelativeFile(__FILE__) << ":" \
                                    << __LINE__ << ": " << message << " (failed: " #condition ")"; \
      throw std::invalid_argument(talon_control_require_stream_.str());                            \
    }                                                                                              \
  } while (false)
