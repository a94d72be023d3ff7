#include "tools/mission/mission_summary.hpp"

#include <cstdio>

namespace talon::tools {

nlohmann::json MissionSummary::ToJson() const {
  nlohmann::json json = {
      {"result", result},
      {"tree", tree},
      {"scenario", scenario},
      {"seed", seed},
      {"balloons_total", balloons_total},
      {"balloons_popped", balloons_popped},
      {"balloons_believed_popped", balloons_believed_popped},
      {"mission_time_s", mission_time_s},
      {"last_pop_time_s", last_pop_time_s},
      {"pop_times_s", pop_times_s},
      {"tree_status", tree_status},
      {"attempts", attempts},
      {"false_approaches", false_approaches},
      {"geofence_interventions", geofence_interventions},
      {"geofence_violations", geofence_violations},
      {"max_fence_excursion_m", max_fence_excursion_m},
      {"crashes", crashes},
      {"ticks", ticks},
      {"frames", frames},
      {"wall_time_s", wall_time_s},
      {"real_time_factor", real_time_factor},
  };
  if (!failed_node.empty()) json["failed_node"] = failed_node;
  if (!failure_message.empty()) json["failure_message"] = failure_message;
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
  if (!failed_node.empty()) text += "; failed at " + failed_node + ": " + failure_message;
  return text;
}

}  // namespace talon::tools
