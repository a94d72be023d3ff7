#include "sim/level_blend.hpp"

namespace talon::sim {

// Cloned for AVX2: twice the width of the default's SSE2, the same bytes.
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void BlendTowardsLevel(
    int level, int alpha, std::uint8_t* bytes, int count) {
  for (int i = 0; i < count; ++i)
    bytes[i] = BlendedLevel(bytes[i], level, alpha);
}

__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void BlendTowardsLevel(
    int level, const std::uint8_t* alpha, std::uint8_t* bytes, int count) {
  for (int i = 0; i < count; ++i)
    bytes[i] = BlendedLevel(bytes[i], level, alpha[i]);
}

}  // namespace talon::sim
