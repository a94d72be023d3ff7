#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "tools/mission/mission_summary.hpp"

namespace talon::tools {

/// One finished campaign run: a line of runs.jsonl. The JSON object holds `key`, `tree`,
/// `scenario`, `seed`, `talon_version`, `wind_mean_speed_m_s`, `detector` and every field of the
/// mission summary (MissionSummary::ToJson) beside them.
struct RunRow {
  std::string key;       ///< RunKey of the tree's and scenario's bytes, seed, version.
  std::string tree;      ///< The tree file as given on the command line.
  std::string scenario;  ///< The scenario file as given on the command line.
  std::uint64_t seed = 0;
  std::string talon_version;  ///< TALON_VERSION of the build that flew it.
  /// The mean wind of the scenario as loaded for this seed (sim::Scenario::wind), what the
  /// report plots success against. None in rows written before it was recorded.
  std::optional<double> wind_mean_speed_m_s;
  /// --detector as flown: "colour" or "dnn:MODEL.onnx"; rows written before it was recorded
  /// were all flown with the colour detector.
  std::string detector = "colour";
  MissionSummary summary;

  nlohmann::json ToJson() const;
  /// True when two rows record the same outcome: every field but the wall-clock ones
  /// (wall_time_s, real_time_factor), which differ from host to host and run to run.
  bool SameOutcome(const RunRow& other) const;
};

/// The row a runs.jsonl object describes. Throws CampaignError saying which field is missing
/// or has the wrong type; the caller adds the file and line.
RunRow RunRowFromJson(const nlohmann::json& json);

/// The row without the wall-clock fields: what SameOutcome compares.
nlohmann::json OutcomeJson(const RunRow& row);

}  // namespace talon::tools
