#include "sim/seeding.hpp"

namespace talon::sim {
namespace {

// SplitMix64 finaliser: spreads nearby seeds (1, 2, 3) to unrelated generator states.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// FNV-1a: a stable hash of the source name, the same on every platform and run.
std::uint64_t HashName(std::string_view name) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : name) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace

std::mt19937_64 MakeNoiseSource(std::uint64_t scenario_seed, std::string_view source_name) {
  return std::mt19937_64(Mix(Mix(scenario_seed) ^ HashName(source_name)));
}

}  // namespace talon::sim
