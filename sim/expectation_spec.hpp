#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace talon::sim {

/// What a scripted scenario test asserts about the missions flown in the scenario, from an
/// `<expect .../>` element. The simulator only carries it; `talon test` flies the scenario
/// once per seed and checks each run's summary. Absent attributes assert nothing.
struct ExpectationSpec {
  int line = 0;  ///< Where it was written, for messages.
  /// The seeds to fly (`seeds="1..8"` or `"3,5,9"`); empty: the scenario's own seed.
  std::vector<std::uint64_t> seeds;
  /// The share of those runs that must meet every other check of the element (1: all).
  double min_success_rate = 1.0;
  std::optional<std::string> result;  ///< success, timeout, crash, tree_failure, incomplete.
  std::optional<int> balloons_popped_min;
  std::optional<double> all_popped_by_s;
  std::optional<int> min_attempts;
  std::optional<int> max_attempts;
  /// At least this many tip touches were turned into misses by the spike-miss fault (so a
  /// test of the retry cannot pass without one).
  std::optional<int> min_spike_misses;
  std::optional<int> max_false_approaches;
  /// Approaches at a distractor (clutter the camera may take for a balloon).
  std::optional<int> max_distractor_approaches;
  std::optional<int> max_geofence_violations;
  std::optional<int> max_crashes;
  std::optional<double> max_mission_time_s;
  /// With several UAVs: the least distance between two, claim conflicts, hand-overs.
  std::optional<double> min_separation_m;
  std::optional<int> max_claim_conflicts;
  std::optional<int> min_handovers;
};

}  // namespace talon::sim
