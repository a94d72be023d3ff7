#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace talon::sim {

/// Returns the generator of one noise source, seeded from the scenario seed and the
/// source's name ("wind", "uav0/gnss", ...). Each source gets its own stream so that adding
/// draws to one (a new sensor, a longer gust filter) never shifts the numbers of another.
std::mt19937_64 MakeNoiseSource(std::uint64_t scenario_seed, std::string_view source_name);

}  // namespace talon::sim
