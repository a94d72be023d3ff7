#include "tools/campaign/tree_aggregate.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace talon::tools {
namespace {

nlohmann::json OrNull(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

std::string Fixed1(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

std::string Seconds(const std::optional<double>& value) {
  if (!value) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", *value);
  return text;
}

TreeAggregate AggregateOne(const std::string& tree, const std::vector<const RunRow*>& rows) {
  TreeAggregate aggregate;
  aggregate.tree = tree;
  std::vector<double> times_s;
  std::vector<double> attempts;
  for (const RunRow* row : rows) {
    const MissionSummary& summary = row->summary;
    ++aggregate.runs;
    ++aggregate.results[summary.result];
    if (summary.result == "success") {
      ++aggregate.successes;
      times_s.push_back(summary.last_pop_time_s);
    }
    attempts.push_back(summary.attempts);
    aggregate.false_approaches += summary.false_approaches;
    aggregate.geofence_interventions += summary.geofence_interventions;
    aggregate.geofence_violations += summary.geofence_violations;
    aggregate.crashes += summary.crashes;
    if (summary.uav_count > 1) ++aggregate.team_runs;
    if (summary.uav_count > 1 && summary.min_separation_m >= 0.0) {
      aggregate.least_separation_m =
          std::min(aggregate.least_separation_m.value_or(summary.min_separation_m),
                   summary.min_separation_m);
    }
    aggregate.claim_conflicts += summary.claim_conflicts;
  }
  if (aggregate.runs > 0) {
    aggregate.success_rate = static_cast<double>(aggregate.successes) / aggregate.runs;
  }
  aggregate.success_wilson95 = WilsonInterval(aggregate.successes, aggregate.runs);
  aggregate.mission_time_median_s = Quantile(times_s, 0.5);
  aggregate.mission_time_p90_s = Quantile(times_s, 0.9);
  aggregate.attempts_median = Quantile(attempts, 0.5);
  return aggregate;
}

}  // namespace

nlohmann::json TreeAggregate::ToJson() const {
  return {
      {"tree", tree},
      {"runs", runs},
      {"successes", successes},
      {"success_rate", success_rate},
      {"success_rate_wilson95", {success_wilson95.low, success_wilson95.high}},
      {"results", results},
      {"mission_time_median_s", OrNull(mission_time_median_s)},
      {"mission_time_p90_s", OrNull(mission_time_p90_s)},
      {"attempts_median", OrNull(attempts_median)},
      {"false_approaches", false_approaches},
      {"geofence_interventions", geofence_interventions},
      {"geofence_violations", geofence_violations},
      {"crashes", crashes},
      {"team_runs", team_runs},
      {"least_separation_m", OrNull(least_separation_m)},
      {"claim_conflicts", claim_conflicts},
  };
}

std::string TreeAggregate::OneLine() const {
  char line[512];
  std::snprintf(
      line, sizeof line,
      "%s: %d/%d success %.1f %% (95 %% CI %.1f-%.1f %%), mission time (last pop) median %s, "
      "p90 %s, attempts median %.1f, %d false approaches, %lld geofence "
      "interventions, %d geofence violations, %d crashes",
      std::filesystem::path(tree).filename().c_str(), successes, runs, 100.0 * success_rate,
      100.0 * success_wilson95.low, 100.0 * success_wilson95.high,
      Seconds(mission_time_median_s).c_str(), Seconds(mission_time_p90_s).c_str(),
      attempts_median.value_or(0.0), false_approaches,
      static_cast<long long>(geofence_interventions), geofence_violations, crashes);
  std::string text = line;
  if (team_runs > 0) {
    const std::string separation =
        least_separation_m ? Fixed1(*least_separation_m) + " m" : std::string("-");
    std::snprintf(line, sizeof line, ", least separation %s, %d claim conflicts",
                  separation.c_str(), claim_conflicts);
    text += line;
  }
  return text;
}

std::vector<RunRow> SortedRows(std::vector<RunRow> rows) {
  std::sort(rows.begin(), rows.end(), [](const RunRow& a, const RunRow& b) {
    return std::tie(a.tree, a.seed, a.key) < std::tie(b.tree, b.seed, b.key);
  });
  return rows;
}

std::vector<TreeAggregate> AggregateByTree(const std::vector<RunRow>& rows) {
  std::map<std::string, std::vector<const RunRow*>> by_tree;
  for (const RunRow& row : rows)
    by_tree[row.tree].push_back(&row);
  std::vector<TreeAggregate> aggregates;
  for (const auto& [tree, tree_rows] : by_tree)
    aggregates.push_back(AggregateOne(tree, tree_rows));
  return aggregates;
}

}  // namespace talon::tools
