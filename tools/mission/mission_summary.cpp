#include "tools/mission/mission_summary.hpp"

#include <cstdio>

namespace talon::tools {

nlohmann::json UavSummary::ToJson() const {
  return {{"uav", uav},
          {"name", name},
          {"failed", failed},
          {"balloons_popped", balloons_popped},
          {"attempts", attempts},
          {"false_approaches", false_approaches},
          {"geofence_interventions", geofence_interventions},
          {"separation_interventions", separation_interventions},
          {"tree_status", tree_status}};
}

nlohmann::json MissionSummary::ToJson() const {
  nlohmann::json json = {
      {"result", result},
      {"tree", tree},
      {"scenario", scenario},
      {"seed", seed},
      {"balloons_total", balloons_total},
      {"balloons_popped", balloons_popped},
      {"spike_misses", spike_misses},
      {"balloons_believed_popped", balloons_believed_popped},
      {"mission_time_s", mission_time_s},
      {"last_pop_time_s", last_pop_time_s},
      {"pop_times_s", pop_times_s},
      {"tree_status", tree_status},
      {"attempts", attempts},
      {"false_approaches", false_approaches},
      {"distractor_approaches", distractor_approaches},
      {"geofence_interventions", geofence_interventions},
      {"geofence_violations", geofence_violations},
      {"max_fence_excursion_m", max_fence_excursion_m},
      {"crashes", crashes},
      {"ticks", ticks},
      {"frames", frames},
      {"depth_fused", depth_fused},
      {"wall_time_s", wall_time_s},
      {"real_time_factor", real_time_factor},
  };
  if (!scenario_draws.empty()) json["scenario_draws"] = scenario_draws;
  if (!mission.empty()) json["mission"] = mission;
  if (!failed_node.empty()) json["failed_node"] = failed_node;
  if (!failure_message.empty()) json["failure_message"] = failure_message;
  if (!kept_frames.is_null()) json["kept_frames"] = kept_frames;
  if (uav_count > 1) {
    json["uav_count"] = uav_count;
    json["uav_failures"] = uav_failures;
    json["min_separation_m"] = min_separation_m;
    json["claim_conflicts"] = claim_conflicts;
    json["handovers"] = handovers;
    json["helps"] = helps;
    json["claims_granted"] = claims_granted;
    json["claims_refused"] = claims_refused;
    json["messages_sent"] = messages_sent;
    json["messages_lost"] = messages_lost;
    nlohmann::json per_uav = nlohmann::json::array();
    for (const UavSummary& uav : uavs)
      per_uav.push_back(uav.ToJson());
    json["uavs"] = std::move(per_uav);
  }
  return json;
}

std::string MissionSummary::OneLine() const {
  char line[320];
  std::snprintf(line, sizeof line,
                "%s: %d/%d balloons popped, mission %.1f s (last pop %.1f s), %d attempts, %d "
                "false approaches, %d crashes, %d geofence violations; %.0fx real time",
                result.c_str(), balloons_popped, balloons_total, mission_time_s, last_pop_time_s,
                attempts, false_approaches, crashes, geofence_violations, real_time_factor);
  std::string text = line;
  if (uav_count > 1) {
    std::snprintf(line, sizeof line,
                  "; %d UAVs (%d failed), min separation %.1f m, %d claim conflicts, %d handovers",
                  uav_count, uav_failures, min_separation_m, claim_conflicts, handovers);
    text += line;
  }
  if (!failed_node.empty()) text += "; failed at " + failed_node + ": " + failure_message;
  return text;
}

}  // namespace talon::tools
