#pragma once

#include <optional>
#include <string>

namespace talon::sim {

/// What a scripted scenario test asserts about the mission flown in the scenario, from an
/// `<expect .../>` element. The simulator only carries it; `talon test` checks it against the
/// run's summary. Absent attributes assert nothing.
struct ExpectationSpec {
  int line = 0;                       ///< Where it was written, for messages.
  std::optional<std::string> result;  ///< success, timeout, crash, tree_failure, incomplete.
  std::optional<int> balloons_popped_min;
  std::optional<double> all_popped_by_s;
  std::optional<int> max_attempts;
  std::optional<int> max_false_approaches;
  std::optional<int> max_geofence_violations;
  std::optional<int> max_crashes;
  std::optional<double> max_mission_time_s;
  /// With several UAVs: the least distance between two, claim conflicts, hand-overs.
  std::optional<double> min_separation_m;
  std::optional<int> max_claim_conflicts;
  std::optional<int> min_handovers;
};

}  // namespace talon::sim
