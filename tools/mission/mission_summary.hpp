#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace talon::tools {

/// One UAV's share of a team mission.
struct UavSummary {
  int uav = 0;
  std::string name;
  bool failed = false;  ///< The scenario failed it.
  int balloons_popped = 0;
  int attempts = 0;
  int false_approaches = 0;
  std::int64_t geofence_interventions = 0;
  std::int64_t separation_interventions = 0;
  std::string tree_status;

  nlohmann::json ToJson() const;
};

/// The outcome of one simulated mission, as `talon run --summary` writes it and `talon test`
/// checks it. Counts come from the simulator's truth (pops, crashes, where the UAV really
/// was) and from the mission loop (approaches, geofence interventions).
struct MissionSummary {
  /// success: every balloon popped, no crash, the tree did not fail. Otherwise crash,
  /// tree_failure (a leaf fault or the tree returned FAILURE), or timeout.
  std::string result = "timeout";
  std::string tree;
  std::string scenario;
  std::uint64_t seed = 0;
  int balloons_total = 0;
  int balloons_popped = 0;
  /// Tip touches the spike-miss fault turned into misses.
  int spike_misses = 0;
  double mission_time_s = 0.0;    ///< When the run ended: the tree finished, a crash, or the limit.
  double last_pop_time_s = -1.0;  ///< When the last balloon popped; -1 if none did.
  std::vector<double> pop_times_s;
  std::string tree_status;  ///< The tree's last status: RUNNING, SUCCESS or FAILURE.
  std::string failed_node;  ///< The path of the node whose fault ended the mission, if any.
  std::string failure_message;
  int attempts = 0;               ///< Approaches flown.
  int false_approaches = 0;       ///< Approaches at something that was not a balloon.
  int distractor_approaches = 0;  ///< Of those, approaches at a distractor (clutter).
  int balloons_believed_popped = 0;
  std::int64_t geofence_interventions = 0;
  int geofence_violations = 0;  ///< Times the UAV really left the geofence.
  double max_fence_excursion_m = 0.0;
  int crashes = 0;
  std::int64_t ticks = 0;
  std::int64_t frames = 0;
  /// Balloon estimates whose range took a depth camera reading (per frame, summed).
  std::int64_t depth_fused = 0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;
  /// The trace's frames sidecar, when one was written: {file, kept, bytes, capped_at_s} (-1:
  /// never capped). Written to JSON only then.
  nlohmann::json kept_frames = nullptr;
  /// The scenario's values drawn from distributions for this seed (JSON array of
  /// {element, attribute, given, value}); empty when it gives none.
  nlohmann::json scenario_draws = nlohmann::json::array();
  /// What the mission was told: {balloon_colours, balloon_count, file}.
  nlohmann::json mission = nlohmann::json::object();

  /// With several UAVs (written to JSON only then): per UAV, and the team's figures.
  int uav_count = 1;
  std::vector<UavSummary> uavs;
  int uav_failures = 0;            ///< UAVs the scenario failed.
  double min_separation_m = -1.0;  ///< Least distance between two UAVs not failed.
  int claim_conflicts = 0;         ///< Episodes of two UAVs approaching one balloon at once.
  int handovers = 0;               ///< Areas handed from a failed UAV to another.
  int helps = 0;                   ///< Areas given to a UAV done with its own, out of another's.
  int claims_granted = 0;
  int claims_refused = 0;
  std::int64_t messages_sent = 0;
  std::int64_t messages_lost = 0;

  nlohmann::json ToJson() const;
  /// "success: 5/5 balloons in 281.3 s (last pop 244.0 s), 6 attempts, 0 false approaches,
  /// 0 crashes, 0 geofence violations; 93x real time".
  std::string OneLine() const;
};

}  // namespace talon::tools
