#include "tools/campaign/campaign_results.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "tools/campaign/campaign_error.hpp"
#include "tools/campaign/campaign_report.hpp"
#include "tools/campaign/paired_comparison.hpp"
#include "tools/campaign/run_cause.hpp"
#include "tools/campaign/run_log.hpp"
#include "tools/campaign/tree_aggregate.hpp"

namespace talon::tools {
namespace {

namespace fs = std::filesystem;

void WriteFileAtomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw CampaignError("cannot write '" + temporary.string() + "'");
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) throw CampaignError("cannot write '" + path.string() + "': " + error.message());
}

/// A CSV field: quoted (quotes doubled) when it holds a comma, quote or line break.
std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

std::string RunsCsv(const std::vector<RunRow>& rows) {
  std::ostringstream csv;
  csv << "key,tree,scenario,seed,talon_version,result,balloons_total,balloons_popped,"
         "mission_time_s,last_pop_time_s,attempts,false_approaches,geofence_interventions,"
         "geofence_violations,crashes,wind_mean_speed_m_s,failed_node,failure_message,cause,"
         "uav_count,min_separation_m,claim_conflicts\n";
  for (const RunRow& row : SortedRows(rows)) {
    const MissionSummary& s = row.summary;
    const bool team = s.uav_count > 1;
    csv << row.key << ',' << CsvField(row.tree) << ',' << CsvField(row.scenario) << ',' << row.seed
        << ',' << CsvField(row.talon_version) << ',' << CsvField(s.result) << ','
        << s.balloons_total << ',' << s.balloons_popped << ',' << Number(s.mission_time_s) << ','
        << Number(s.last_pop_time_s) << ',' << s.attempts << ',' << s.false_approaches << ','
        << s.geofence_interventions << ',' << s.geofence_violations << ',' << s.crashes << ','
        << (row.wind_mean_speed_m_s ? Number(*row.wind_mean_speed_m_s) : "") << ','
        << CsvField(s.failed_node) << ',' << CsvField(s.failure_message) << ','
        << CsvField(RunCause(row)) << ',' << s.uav_count << ','
        << (team && s.min_separation_m >= 0.0 ? Number(s.min_separation_m) : "") << ','
        << (team ? std::to_string(s.claim_conflicts) : "") << '\n';
  }
  return csv.str();
}

}  // namespace

void WriteCampaignResults(const std::string& dir, const std::vector<RunRow>& rows) {
  nlohmann::json trees = nlohmann::json::array();
  for (const TreeAggregate& aggregate : AggregateByTree(rows))
    trees.push_back(aggregate.ToJson());
  nlohmann::json comparisons = nlohmann::json::array();
  for (const PairedComparison& comparison : CompareTrees(rows))
    comparisons.push_back(comparison.ToJson());
  const nlohmann::json aggregate = {
      {"talon_version", TALON_VERSION}, {"trees", trees}, {"comparisons", comparisons}};
  WriteFileAtomically(fs::path(dir) / kAggregateJson, aggregate.dump(2) + "\n");
  WriteFileAtomically(fs::path(dir) / kRunsCsv, RunsCsv(rows));
  WriteFileAtomically(fs::path(dir) / kReportHtml, MakeCampaignReport(rows, dir));
}

void WriteRunRows(const std::string& path, const std::vector<RunRow>& rows) {
  std::string text;
  for (const RunRow& row : SortedRows(rows))
    text += row.ToJson().dump() + "\n";
  WriteFileAtomically(path, text);
}

void CheckOneKeyPerTreeAndSeed(const std::vector<RunRow>& rows) {
  std::map<std::pair<std::string, std::uint64_t>, const RunRow*> seen;
  for (const RunRow& row : rows) {
    const auto [it, inserted] = seen.emplace(std::pair(row.tree, row.seed), &row);
    if (!inserted && it->second->key != row.key) {
      throw CampaignError("tree " + row.tree + " seed " + std::to_string(row.seed) +
                          " was flown under two keys (" + it->second->key + ", " + row.key +
                          "): the tree or scenario file, or the Talon version (" +
                          it->second->talon_version + ", " + row.talon_version +
                          "), differ between the results");
    }
  }
}

std::vector<RunRow> MergeRunFolders(const std::vector<std::string>& dirs) {
  std::vector<RunRow> merged;
  std::map<std::string, std::pair<std::size_t, std::string>> by_key;  // index, folder
  for (const std::string& dir : dirs) {
    const fs::path path = fs::path(dir) / kRunsJsonl;
    if (!fs::is_regular_file(path)) {
      throw CampaignError(dir + ": not a campaign folder (no " + kRunsJsonl + ")");
    }
    for (RunRow& row : ReadRunRows(path.string())) {
      const auto it = by_key.find(row.key);
      if (it == by_key.end()) {
        by_key.emplace(row.key, std::pair(merged.size(), dir));
        merged.push_back(std::move(row));
      } else if (!merged[it->second.first].SameOutcome(row)) {
        throw CampaignError("run " + row.key + " (tree " + row.tree + " seed " +
                            std::to_string(row.seed) + ") has different outcomes in " +
                            it->second.second + " and " + dir);
      }
    }
  }
  CheckOneKeyPerTreeAndSeed(merged);
  return merged;
}

}  // namespace talon::tools
