#pragma once

#include <cstdint>

namespace talon::sim {

/// A see-through layer of the given level over bytes: each byte moves towards level by
/// alpha / 256, p += (level - p) * alpha / 256 rounded down, in integers (so an AVX2 build and
/// an SSE2 one give the same bytes).
inline std::uint8_t BlendedLevel(int p, int level, int alpha) {
  return static_cast<std::uint8_t>(p + (((level - p) * alpha) >> 8));
}

/// BlendedLevel over bytes[0, count) with one alpha (a net's even coverage).
void BlendTowardsLevel(int level, int alpha, std::uint8_t* bytes, int count);

/// BlendedLevel over bytes[0, count), byte i with alpha[i] (drawn cords).
void BlendTowardsLevel(int level, const std::uint8_t* alpha, std::uint8_t* bytes, int count);

}  // namespace talon::sim
