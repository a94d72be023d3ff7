#pragma once

#include <stdexcept>
#include <string>

/// Fails loudly on a broken invariant (NaN in a state, dt <= 0): throws std::logic_error
/// naming the file, the line and the condition. Library code never catches it.
#define TALON_SIM_CHECK(condition)                                                    \
  do {                                                                                \
    if (!(condition)) {                                                               \
      throw std::logic_error(std::string(__FILE__) + ":" + std::to_string(__LINE__) + \
                             ": invariant failed: " #condition);                      \
    }                                                                                 \
  } while (false)
