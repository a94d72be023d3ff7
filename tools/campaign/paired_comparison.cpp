#include "tools/campaign/paired_comparison.hpp"

#include <cstdio>
#include <filesystem>
#include <map>

namespace talon::tools {
namespace {

std::string FileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

bool Succeeded(const MissionSummary& summary) {
  return summary.result == "success";
}

std::string PValue(double p) {
  if (p < 0.001) return "p < 0.001";
  char text[32];
  std::snprintf(text, sizeof text, "p = %.3f", p);
  return text;
}

using SeedRows = std::map<std::uint64_t, const RunRow*>;

PairedComparison CompareTwo(const std::string& tree_a, const SeedRows& a, const std::string& tree_b,
                            const SeedRows& b) {
  PairedComparison comparison;
  comparison.tree_a = tree_a;
  comparison.tree_b = tree_b;
  int successes_a = 0;
  int successes_b = 0;
  std::vector<double> time_differences_s;
  for (const auto& [seed, row_a] : a) {
    const auto found = b.find(seed);
    if (found == b.end()) continue;
    const MissionSummary& run_a = row_a->summary;
    const MissionSummary& run_b = found->second->summary;
    ++comparison.paired_seeds;
    const int better = CompareRunsOfOneSeed(run_a, run_b);
    comparison.a_better += better < 0 ? 1 : 0;
    comparison.b_better += better > 0 ? 1 : 0;
    comparison.ties += better == 0 ? 1 : 0;
    successes_a += Succeeded(run_a) ? 1 : 0;
    successes_b += Succeeded(run_b) ? 1 : 0;
    comparison.only_a_success += Succeeded(run_a) && !Succeeded(run_b) ? 1 : 0;
    comparison.only_b_success += !Succeeded(run_a) && Succeeded(run_b) ? 1 : 0;
    if (Succeeded(run_a) && Succeeded(run_b)) {
      time_differences_s.push_back(run_b.last_pop_time_s - run_a.last_pop_time_s);
    }
  }
  if (comparison.paired_seeds > 0) {
    comparison.success_rate_a = static_cast<double>(successes_a) / comparison.paired_seeds;
    comparison.success_rate_b = static_cast<double>(successes_b) / comparison.paired_seeds;
  }
  comparison.mcnemar_p = ExactMcNemarP(comparison.only_a_success, comparison.only_b_success);
  comparison.both_success_seeds = static_cast<int>(time_differences_s.size());
  comparison.time_difference_median_s = Quantile(time_differences_s, 0.5);
  comparison.time_difference_ci95_s =
      BootstrapMedianInterval95(time_differences_s, kBootstrapResamples, kBootstrapSeed);
  return comparison;
}

}  // namespace

int CompareRunsOfOneSeed(const MissionSummary& a, const MissionSummary& b) {
  if (Succeeded(a) != Succeeded(b)) return Succeeded(a) ? -1 : 1;
  if (Succeeded(a)) {
    if (a.last_pop_time_s == b.last_pop_time_s) return 0;
    return a.last_pop_time_s < b.last_pop_time_s ? -1 : 1;
  }
  if (a.balloons_popped == b.balloons_popped) return 0;
  return a.balloons_popped > b.balloons_popped ? -1 : 1;
}

nlohmann::json PairedComparison::ToJson() const {
  nlohmann::json json = {
      {"tree_a", tree_a},
      {"tree_b", tree_b},
      {"paired_seeds", paired_seeds},
      {"a_better", a_better},
      {"b_better", b_better},
      {"ties", ties},
      {"only_a_success", only_a_success},
      {"only_b_success", only_b_success},
      {"success_rate_a", success_rate_a},
      {"success_rate_b", success_rate_b},
      {"success_rate_difference_b_minus_a", success_rate_b - success_rate_a},
      {"mcnemar_exact_p", mcnemar_p},
      {"both_success_seeds", both_success_seeds},
      {"time_difference_median_s", nullptr},
      {"time_difference_bootstrap95_s", nullptr},
      {"bootstrap_resamples", kBootstrapResamples},
      {"bootstrap_seed", kBootstrapSeed},
      {"verdict", Verdict()},
      {"time_verdict", TimeLine()},
  };
  if (time_difference_median_s) json["time_difference_median_s"] = *time_difference_median_s;
  if (time_difference_ci95_s) {
    json["time_difference_bootstrap95_s"] = {time_difference_ci95_s->low,
                                             time_difference_ci95_s->high};
  }
  return json;
}

std::string PairedComparison::Verdict() const {
  const std::string a = FileName(tree_a);
  const std::string b = FileName(tree_b);
  char rates[200];
  if (paired_seeds == 0) return "no seed flown by both " + a + " and " + b;
  const bool b_ahead = success_rate_b > success_rate_a;
  if (mcnemar_p < kVerdictAlpha && success_rate_a != success_rate_b) {
    std::snprintf(rates, sizeof rates, ": %.1f %% vs %.1f %%, %s (exact McNemar, %d paired seeds)",
                  100.0 * (b_ahead ? success_rate_b : success_rate_a),
                  100.0 * (b_ahead ? success_rate_a : success_rate_b), PValue(mcnemar_p).c_str(),
                  paired_seeds);
    return (b_ahead ? b : a) + " pops all balloons more often than " + (b_ahead ? a : b) + rates;
  }
  std::snprintf(rates, sizeof rates, ": %.1f %% vs %.1f %%, %s (exact McNemar, %d paired seeds)",
                100.0 * success_rate_a, 100.0 * success_rate_b, PValue(mcnemar_p).c_str(),
                paired_seeds);
  return "no significant difference in success between " + a + " and " + b + rates;
}

std::string PairedComparison::TimeLine() const {
  const std::string a = FileName(tree_a);
  const std::string b = FileName(tree_b);
  if (!time_difference_median_s || !time_difference_ci95_s) {
    return "mission time: no seed on which both " + a + " and " + b + " succeeded";
  }
  char text[320];
  std::snprintf(text, sizeof text,
                "mission time (last pop), %s - %s over the %d seeds both succeeded: median "
                "%+.1f s (95 %% bootstrap CI %+.1f to %+.1f s): ",
                b.c_str(), a.c_str(), both_success_seeds, *time_difference_median_s,
                time_difference_ci95_s->low, time_difference_ci95_s->high);
  std::string line = text;
  if (time_difference_ci95_s->high < 0.0) return line + b + " is faster";
  if (time_difference_ci95_s->low > 0.0) return line + a + " is faster";
  return line + "no clear difference";
}

std::string PairedComparison::WinsLine() const {
  return FileName(tree_a) + " vs " + FileName(tree_b) + " on " + std::to_string(paired_seeds) +
         " seeds: " + FileName(tree_a) + " better " + std::to_string(a_better) + ", " +
         FileName(tree_b) + " better " + std::to_string(b_better) + ", ties " +
         std::to_string(ties);
}

std::vector<PairedComparison> CompareTrees(const std::vector<RunRow>& rows) {
  std::map<std::string, SeedRows> by_tree;
  for (const RunRow& row : rows)
    by_tree[row.tree][row.seed] = &row;
  std::vector<PairedComparison> comparisons;
  for (auto a = by_tree.begin(); a != by_tree.end(); ++a) {
    for (auto b = std::next(a); b != by_tree.end(); ++b)
      comparisons.push_back(CompareTwo(a->first, a->second, b->first, b->second));
  }
  return comparisons;
}

}  // namespace talon::tools
