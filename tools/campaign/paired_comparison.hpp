#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tools/campaign/campaign_statistics.hpp"
#include "tools/campaign/run_row.hpp"

namespace talon::tools {

/// Which of two runs of the same seed did better: a success beats a failure; of two
/// successes the earlier last pop wins; of two failures the one that popped more balloons
/// wins. Anything else is a tie. Negative: `a` better, positive: `b` better, 0: tie.
int CompareRunsOfOneSeed(const MissionSummary& a, const MissionSummary& b);

/// Two trees flown on the same seeds, compared seed by seed (paired): tree_a before tree_b in
/// sorted order. Only seeds both trees flew count.
struct PairedComparison {
  std::string tree_a;
  std::string tree_b;
  int paired_seeds = 0;
  int a_better = 0;  ///< CompareRunsOfOneSeed, seed by seed.
  int b_better = 0;
  int ties = 0;
  int only_a_success = 0;  ///< McNemar's discordant pairs.
  int only_b_success = 0;
  double success_rate_a = 0.0;  ///< Over the paired seeds.
  double success_rate_b = 0.0;
  double mcnemar_p = 1.0;  ///< ExactMcNemarP(only_a_success, only_b_success).
  /// Seeds both trees succeeded on, and over those, the median of (last pop of B - last pop of
  /// A) with its bootstrap 95 % interval (seeds resampled in pairs): negative means B is faster.
  int both_success_seeds = 0;
  std::optional<double> time_difference_median_s;
  std::optional<ValueInterval> time_difference_ci95_s;

  nlohmann::json ToJson() const;
  /// "B pops all balloons more often than A: 97.2 % vs 91.0 %, p = 0.003 (exact McNemar, 200
  /// paired seeds)" below p = 0.05, else "no significant difference in success between A and
  /// B: ...". Trees by file name.
  std::string Verdict() const;
  /// "mission time (last pop), B - A over the 170 seeds both succeeded: median -12.3 s (95 %
  /// bootstrap CI -15.0 to -8.1 s): B is faster", or "... no clear difference".
  std::string TimeLine() const;
  /// "A vs B on 200 seeds: A better 20, B better 150, ties 30".
  std::string WinsLine() const;
};

/// The significance level of the verdict line.
inline constexpr double kVerdictAlpha = 0.05;
/// Bootstrap resamples and the fixed seed that makes the interval reproducible.
inline constexpr int kBootstrapResamples = 10000;
inline constexpr std::uint64_t kBootstrapSeed = 20200;

/// One comparison per pair of trees in `rows` (sorted by tree), none with fewer than two.
std::vector<PairedComparison> CompareTrees(const std::vector<RunRow>& rows);

}  // namespace talon::tools
