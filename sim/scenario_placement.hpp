#pragma once

#include <cstdint>
#include <vector>

#include "sim/arena_spec.hpp"
#include "sim/balloon_spec.hpp"

namespace talon::sim {

/// A request for balloons placed at random: how many, how they look, where they may go.
struct RandomBalloons {
  int count = 0;
  BalloonSpec look;
  double min_height_m = 2.0;
  double max_height_m = 4.0;
  /// Least distance from the nets.
  double margin_m = 8.0;
  /// Least distance between two balloons' poles (and from the take-off zone).
  double min_separation_m = 6.0;
};

/// Appends request.count balloons to `balloons`, uniformly at random in the arena from the
/// seed, each at least min_separation_m from the others (listed ones included) and from the
/// take-off zone. Ids continue from balloons.size(). Returns false, adding nothing, if they
/// do not fit after many tries.
bool PlaceRandomBalloons(const RandomBalloons& request, const ArenaSpec& arena, std::uint64_t seed,
                         std::vector<BalloonSpec>& balloons);

}  // namespace talon::sim
