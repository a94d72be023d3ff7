#include "tools/campaign/run_row.hpp"

#include "tools/campaign/campaign_error.hpp"

namespace talon::tools {
namespace {

using nlohmann::json;

template <typename T>
T Required(const json& object, const char* name) {
  const auto it = object.find(name);
  if (it == object.end()) throw CampaignError(std::string("no \"") + name + "\" field");
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    throw CampaignError(std::string("field \"") + name + "\" has the wrong type: " + it->dump());
  }
}

template <typename T>
T Optional(const json& object, const char* name, T fallback) {
  return object.contains(name) ? Required<T>(object, name) : fallback;
}

UavSummary UavSummaryFromJson(const json& object) {
  if (!object.is_object()) throw CampaignError("a \"uavs\" entry is not a JSON object");
  UavSummary uav;
  uav.uav = Required<int>(object, "uav");
  uav.name = Optional<std::string>(object, "name", "");
  uav.failed = Optional<bool>(object, "failed", false);
  uav.balloons_popped = Optional<int>(object, "balloons_popped", 0);
  uav.attempts = Optional<int>(object, "attempts", 0);
  uav.false_approaches = Optional<int>(object, "false_approaches", 0);
  uav.geofence_interventions = Optional<std::int64_t>(object, "geofence_interventions", 0);
  uav.separation_interventions = Optional<std::int64_t>(object, "separation_interventions", 0);
  uav.tree_status = Optional<std::string>(object, "tree_status", "");
  return uav;
}

// A team's figures, written only for several UAVs; rows written before they were kept read
// as a team of one.
void ReadTeamFields(const json& object, MissionSummary& s) {
  s.uav_count = Optional<int>(object, "uav_count", 1);
  if (s.uav_count <= 1) return;
  s.uav_failures = Optional<int>(object, "uav_failures", 0);
  s.min_separation_m = Optional<double>(object, "min_separation_m", -1.0);
  s.claim_conflicts = Optional<int>(object, "claim_conflicts", 0);
  s.handovers = Optional<int>(object, "handovers", 0);
  s.helps = Optional<int>(object, "helps", 0);
  s.claims_granted = Optional<int>(object, "claims_granted", 0);
  s.claims_refused = Optional<int>(object, "claims_refused", 0);
  s.messages_sent = Optional<std::int64_t>(object, "messages_sent", 0);
  s.messages_lost = Optional<std::int64_t>(object, "messages_lost", 0);
  for (const json& uav : Optional<json>(object, "uavs", json::array()))
    s.uavs.push_back(UavSummaryFromJson(uav));
}

}  // namespace

json RunRow::ToJson() const {
  json row = summary.ToJson();
  row["key"] = key;
  row["tree"] = tree;
  row["scenario"] = scenario;
  row["seed"] = seed;
  row["talon_version"] = talon_version;
  if (wind_mean_speed_m_s) row["wind_mean_speed_m_s"] = *wind_mean_speed_m_s;
  row["detector"] = detector;
  return row;
}

json OutcomeJson(const RunRow& row) {
  json outcome = row.ToJson();
  outcome.erase("wall_time_s");
  outcome.erase("real_time_factor");
  return outcome;
}

bool RunRow::SameOutcome(const RunRow& other) const {
  return OutcomeJson(*this) == OutcomeJson(other);
}

RunRow RunRowFromJson(const json& object) {
  if (!object.is_object()) throw CampaignError("not a JSON object");
  RunRow row;
  row.key = Required<std::string>(object, "key");
  row.tree = Required<std::string>(object, "tree");
  row.scenario = Required<std::string>(object, "scenario");
  row.seed = Required<std::uint64_t>(object, "seed");
  row.talon_version = Required<std::string>(object, "talon_version");
  // Rows written before the units were spelled one way name it wind_mean_speed_mps.
  for (const char* wind_key : {"wind_mean_speed_m_s", "wind_mean_speed_mps"}) {
    if (object.contains(wind_key)) {
      row.wind_mean_speed_m_s = Required<double>(object, wind_key);
      break;
    }
  }
  row.detector = Optional<std::string>(object, "detector", "colour");
  MissionSummary& s = row.summary;
  s.result = Required<std::string>(object, "result");
  s.tree = row.tree;
  s.scenario = row.scenario;
  s.seed = row.seed;
  s.balloons_total = Required<int>(object, "balloons_total");
  s.balloons_popped = Required<int>(object, "balloons_popped");
  s.mission_time_s = Required<double>(object, "mission_time_s");
  s.last_pop_time_s = Required<double>(object, "last_pop_time_s");
  s.pop_times_s = Optional<std::vector<double>>(object, "pop_times_s", {});
  s.tree_status = Optional<std::string>(object, "tree_status", "");
  s.failed_node = Optional<std::string>(object, "failed_node", "");
  s.failure_message = Optional<std::string>(object, "failure_message", "");
  s.spike_misses = Optional<int>(object, "spike_misses", 0);
  s.attempts = Required<int>(object, "attempts");
  s.false_approaches = Required<int>(object, "false_approaches");
  s.balloons_believed_popped = Optional<int>(object, "balloons_believed_popped", 0);
  s.distractor_approaches = Optional<int>(object, "distractor_approaches", 0);
  s.geofence_interventions = Required<std::int64_t>(object, "geofence_interventions");
  s.geofence_violations = Required<int>(object, "geofence_violations");
  s.max_fence_excursion_m = Optional<double>(object, "max_fence_excursion_m", 0.0);
  s.crashes = Required<int>(object, "crashes");
  s.ticks = Optional<std::int64_t>(object, "ticks", 0);
  s.frames = Optional<std::int64_t>(object, "frames", 0);
  s.depth_fused = Optional<std::int64_t>(object, "depth_fused", 0);
  s.wall_time_s = Optional<double>(object, "wall_time_s", 0.0);
  s.real_time_factor = Optional<double>(object, "real_time_factor", 0.0);
  ReadTeamFields(object, s);
  return row;
}

}  // namespace talon::tools
