#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

/// Throws std::invalid_argument naming file:line, the failed condition and what was expected.
/// Used for degenerate parameters and broken invariants (NaN state, dt <= 0): the library
/// never catches, so the runner reports the first failure with its place.
#define TALON_CONTROL_REQUIRE(condition, message)                                     \
  do {                                                                                \
    if (!(condition)) {                                                               \
      std::ostringstream talon_control_require_stream_;                               \
      talon_control_require_stream_ << __FILE__ << ":" << __LINE__ << ": " << message \
                                    << " (failed: " #condition ")";                   \
      throw std::invalid_argument(talon_control_require_stream_.str());               \
    }                                                                                 \
  } while (false)
