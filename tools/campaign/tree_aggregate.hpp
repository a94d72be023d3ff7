#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tools/campaign/campaign_statistics.hpp"
#include "tools/campaign/run_row.hpp"

namespace talon::tools {

/// What a campaign says about one tree over its seeds.
struct TreeAggregate {
  std::string tree;
  int runs = 0;
  int successes = 0;  ///< Runs whose result is "success".
  double success_rate = 0.0;
  ProportionInterval success_wilson95;
  std::map<std::string, int> results;  ///< Runs per result: success, timeout, crash, ...
  /// Median and 90th percentile of last_pop_time_s over the successful runs; none without.
  std::optional<double> mission_time_median_s;
  std::optional<double> mission_time_p90_s;
  std::optional<double> attempts_median;  ///< Over every run.
  int false_approaches = 0;               ///< Sums over every run, as are the rest.
  std::int64_t geofence_interventions = 0;
  int geofence_violations = 0;
  int crashes = 0;
  /// Over the runs flown by a team (team_runs of them): the least distance between two UAVs
  /// in any of them, and the episodes of two approaching one balloon at once. None and 0 for
  /// a single UAV.
  int team_runs = 0;
  std::optional<double> least_separation_m;
  int claim_conflicts = 0;

  nlohmann::json ToJson() const;
  /// "mbzirc_single.xml: 18/20 success 90.0 % (95 % CI 69.9-97.2 %), mission time (last pop) median
  /// 231.4 s, p90 250.1 s, attempts median 6, 0 false approaches, ..."; a team's least
  /// separation and claim conflicts at the end.
  std::string OneLine() const;
};

/// Rows sorted by tree, then seed: the order every output is written in, whatever -j was.
std::vector<RunRow> SortedRows(std::vector<RunRow> rows);

/// One aggregate per tree, sorted by tree. The rows' order does not matter.
std::vector<TreeAggregate> AggregateByTree(const std::vector<RunRow>& rows);

}  // namespace talon::tools
