// The campaign's statistics and its text, against hand-computed values: the exact binomial tail
// and McNemar test, the bootstrap interval, paired comparison of two trees seed by seed, the
// one-line causes of failed runs, the progress lines, histogram bins and seed ranges.
#include "tools/campaign/campaign_statistics.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "test_files.hpp"
#include "tools/campaign/campaign_report.hpp"
#include "tools/campaign/paired_comparison.hpp"
#include "tools/campaign/progress_meter.hpp"
#include "tools/campaign/report_charts.hpp"
#include "tools/campaign/run_cause.hpp"

namespace talon::tools {
namespace {

using talon::tools::test::Contains;

RunRow Row(const std::string& tree, std::uint64_t seed, const std::string& result,
           double last_pop_time_s, int popped = 5) {
  RunRow row;
  row.tree = tree;
  row.scenario = "s.xml";
  row.seed = seed;
  row.summary.result = result;
  row.summary.balloons_total = 5;
  row.summary.balloons_popped = result == "success" ? 5 : popped;
  row.summary.last_pop_time_s = last_pop_time_s;
  row.summary.mission_time_s = result == "timeout" ? 900.0 : last_pop_time_s + 30.0;
  return row;
}

TEST(CampaignStatistics, BinomialHalfLowerTailMatchesHandSums) {
  // n = 10: C(10, 0) + C(10, 1) = 11 of 1024; n = 12, k = 2: 1 + 12 + 66 = 79 of 4096.
  EXPECT_NEAR(BinomialHalfLowerTail(1, 10), 11.0 / 1024.0, 1e-15);
  EXPECT_NEAR(BinomialHalfLowerTail(2, 12), 79.0 / 4096.0, 1e-15);
  EXPECT_NEAR(BinomialHalfLowerTail(0, 5), 1.0 / 32.0, 1e-15);
  // The middle of n = 4: (1 + 4 + 6) / 16.
  EXPECT_NEAR(BinomialHalfLowerTail(2, 4), 11.0 / 16.0, 1e-15);
  EXPECT_EQ(BinomialHalfLowerTail(7, 7), 1.0);
  // Large n does not overflow: n = 2000, k = 0 is 2^-2000, below the smallest double.
  EXPECT_EQ(BinomialHalfLowerTail(0, 2000), 0.0);
  EXPECT_NEAR(BinomialHalfLowerTail(1000, 2000), 0.5 + 0.5 * 0.017839, 1e-5);
}

TEST(CampaignStatistics, ExactMcNemarMatchesHandComputedValues) {
  // b = 1, c = 9: 2 * 11 / 1024 = 0.021484375.
  EXPECT_NEAR(ExactMcNemarP(1, 9), 0.021484375, 1e-12);
  EXPECT_NEAR(ExactMcNemarP(9, 1), 0.021484375, 1e-12);
  // b = 0, c = 5: 2 / 32; b = 2, c = 10: 2 * 79 / 4096.
  EXPECT_NEAR(ExactMcNemarP(0, 5), 0.0625, 1e-12);
  EXPECT_NEAR(ExactMcNemarP(2, 10), 158.0 / 4096.0, 1e-12);
  // b = 40, c = 60: 2 P(X <= 40), X ~ Bin(100, 1/2) = 2 * 0.0284439668 (the exact sum of
  // C(100, i) / 2^100 for i <= 40, in rational arithmetic).
  EXPECT_NEAR(ExactMcNemarP(40, 60), 0.0568879336, 1e-8);
  EXPECT_EQ(ExactMcNemarP(3, 3), 1.0);
  EXPECT_EQ(ExactMcNemarP(0, 0), 1.0);
}

TEST(CampaignStatistics, BootstrapMedianIntervalIsReproducibleAndBracketsTheMedian) {
  const std::vector<double> values = {-3, 1, 4, -1, 5, -9, 2, 6, -5, 3, 5, -8, 9, 7, -9, 3};
  const auto once = BootstrapMedianInterval95(values, 2000, 7);
  const auto again = BootstrapMedianInterval95(values, 2000, 7);
  ASSERT_TRUE(once.has_value());
  EXPECT_EQ(once->low, again->low);
  EXPECT_EQ(once->high, again->high);
  const double median = *Quantile(values, 0.5);
  EXPECT_LE(once->low, median);
  EXPECT_GE(once->high, median);
  EXPECT_GE(once->low, -9.0);
  EXPECT_LE(once->high, 9.0);
  EXPECT_LT(once->low, once->high);
  // Every difference equal: every resample's median is that value.
  const auto constant = BootstrapMedianInterval95({-4, -4, -4}, 500, 1);
  EXPECT_EQ(constant->low, -4.0);
  EXPECT_EQ(constant->high, -4.0);
  EXPECT_FALSE(BootstrapMedianInterval95({}, 500, 1).has_value());
}

TEST(PairedComparison, SuccessFirstThenTimeThenBalloonsDecideEachSeed) {
  EXPECT_LT(CompareRunsOfOneSeed(Row("a", 1, "success", 300).summary,
                                 Row("b", 1, "timeout", -1, 4).summary),
            0);
  EXPECT_GT(CompareRunsOfOneSeed(Row("a", 1, "success", 300).summary,
                                 Row("b", 1, "success", 200).summary),
            0);
  EXPECT_EQ(CompareRunsOfOneSeed(Row("a", 1, "success", 200).summary,
                                 Row("b", 1, "success", 200).summary),
            0);
  EXPECT_LT(CompareRunsOfOneSeed(Row("a", 1, "timeout", -1, 4).summary,
                                 Row("b", 1, "crash", -1, 2).summary),
            0);
  EXPECT_EQ(CompareRunsOfOneSeed(Row("a", 1, "timeout", -1, 3).summary,
                                 Row("b", 1, "crash", -1, 3).summary),
            0);
}

TEST(PairedComparison, CountsDiscordantSeedsAndGivesTheVerdict) {
  // Given 12 seeds: on seed 1 only A succeeds, on seeds 2..10 only B (b = 1, c = 9), on 11 and
  // 12 both, B 10 s faster on each; seed 13 is flown by A only and does not count.
  std::vector<RunRow> rows;
  rows.push_back(Row("x/a.xml", 1, "success", 300));
  rows.push_back(Row("x/b.xml", 1, "timeout", -1, 2));
  for (std::uint64_t seed = 2; seed <= 10; ++seed) {
    rows.push_back(Row("x/a.xml", seed, "timeout", -1, 3));
    rows.push_back(Row("x/b.xml", seed, "success", 250));
  }
  for (std::uint64_t seed = 11; seed <= 12; ++seed) {
    rows.push_back(Row("x/a.xml", seed, "success", 260));
    rows.push_back(Row("x/b.xml", seed, "success", 250));
  }
  rows.push_back(Row("x/a.xml", 13, "success", 100));

  const std::vector<PairedComparison> comparisons = CompareTrees(rows);

  ASSERT_EQ(comparisons.size(), 1u);
  const PairedComparison& c = comparisons[0];
  EXPECT_EQ(c.tree_a, "x/a.xml");
  EXPECT_EQ(c.paired_seeds, 12);
  EXPECT_EQ(c.only_a_success, 1);
  EXPECT_EQ(c.only_b_success, 9);
  EXPECT_EQ(c.a_better, 1);
  EXPECT_EQ(c.b_better, 11);
  EXPECT_EQ(c.ties, 0);
  EXPECT_NEAR(c.success_rate_a, 3.0 / 12.0, 1e-12);
  EXPECT_NEAR(c.success_rate_b, 11.0 / 12.0, 1e-12);
  EXPECT_NEAR(c.mcnemar_p, 0.021484375, 1e-12);
  EXPECT_EQ(c.both_success_seeds, 2);
  EXPECT_DOUBLE_EQ(*c.time_difference_median_s, -10.0);
  EXPECT_DOUBLE_EQ(c.time_difference_ci95_s->high, -10.0);
  EXPECT_EQ(c.Verdict(),
            "b.xml pops all balloons more often than a.xml: 91.7 % vs 25.0 %, p = 0.021 (exact "
            "McNemar, 12 paired seeds)");
  EXPECT_TRUE(Contains(c.TimeLine(), "median -10.0 s")) << c.TimeLine();
  EXPECT_TRUE(Contains(c.TimeLine(), "b.xml is faster")) << c.TimeLine();
  EXPECT_EQ(c.WinsLine(), "a.xml vs b.xml on 12 seeds: a.xml better 1, b.xml better 11, ties 0");
  EXPECT_EQ(c.ToJson()["mcnemar_exact_p"], c.mcnemar_p);
}

TEST(PairedComparison, NoSignificantDifferenceIsSaidSo) {
  // b = 1, c = 2: p = 2 * (1 + 3) / 8 = 1.
  const std::vector<RunRow> rows = {
      Row("a.xml", 1, "success", 100),   Row("b.xml", 1, "timeout", -1, 1),
      Row("a.xml", 2, "timeout", -1, 1), Row("b.xml", 2, "success", 100),
      Row("a.xml", 3, "timeout", -1, 1), Row("b.xml", 3, "success", 100)};
  const PairedComparison c = CompareTrees(rows).at(0);
  EXPECT_EQ(c.Verdict(),
            "no significant difference in success between a.xml and b.xml: 33.3 % vs 66.7 %, "
            "p = 1.000 (exact McNemar, 3 paired seeds)");
  EXPECT_TRUE(Contains(c.TimeLine(), "no seed on which both")) << c.TimeLine();
  EXPECT_TRUE(CompareTrees({Row("a.xml", 1, "success", 100)}).empty());
}

TEST(RunCause, SaysWhyARunFailedInOneLine) {
  RunRow timeout = Row("a.xml", 1, "timeout", -1, 3);
  EXPECT_EQ(RunCause(timeout), "timeout at 900.0 s with 2 of 5 balloons left");
  RunRow tree_failure = Row("a.xml", 1, "tree_failure", -1, 4);
  tree_failure.summary.mission_time_s = 120.0;
  tree_failure.summary.failed_node = "Mission/Intercept/Approach";
  tree_failure.summary.failure_message = "target lost";
  EXPECT_EQ(RunCause(tree_failure),
            "tree failure at Mission/Intercept/Approach: target lost (120.0 s, 1 of 5 balloons "
            "left)");
  RunRow crash = Row("a.xml", 1, "crash", -1, 2);
  crash.summary.mission_time_s = 41.25;
  EXPECT_EQ(RunCause(crash), "UAV crash at 41.2 s (2 of 5 popped)");
  RunRow worker = Row("a.xml", 1, kWorkerCrash, -1, 0);
  worker.summary.failure_message = "signal 11 (SIGSEGV)";
  EXPECT_EQ(RunCause(worker), "worker process crashed: signal 11 (SIGSEGV)");
  RunRow fenced = Row("a.xml", 1, "success", 200);
  EXPECT_FALSE(RunFailed(fenced));
  EXPECT_EQ(RunCause(fenced), "");
  fenced.summary.geofence_violations = 2;
  fenced.summary.max_fence_excursion_m = 1.26;
  EXPECT_TRUE(RunFailed(fenced));
  EXPECT_EQ(RunCause(fenced), "2 geofence violations (max 1.3 m out)");
}

TEST(ProgressMeter, RateAndEtaFromTheElapsedTime) {
  // 3 of 10 in 45 s: 4 runs a minute, 7 left at 15 s each = 105 s.
  const Progress progress{3, 10, 45.0};
  EXPECT_DOUBLE_EQ(progress.RunsPerMinute(), 4.0);
  EXPECT_DOUBLE_EQ(progress.EtaSeconds(), 105.0);
  EXPECT_EQ(ProgressSummary(progress), "3/10 (30 %), 4.0 runs/min, ETA 1 min 45 s");
  EXPECT_EQ(PlainProgressLine(progress, "a.xml seed 3: success 200.0 s"),
            "[3/10] a.xml seed 3: success 200.0 s; 30 %, 4.0 runs/min, ETA 1 min 45 s");
  EXPECT_EQ(ProgressBar(progress, 10),
            "\r[###.......] 3/10 (30 %), 4.0 runs/min, ETA 1 min 45 s\033[K");
  EXPECT_EQ(ProgressSummary({0, 10, 5.0}), "0/10 (0 %), 0.0 runs/min, ETA ?");
  EXPECT_EQ(HumanDuration(7265.0), "2 h 01 min");
  EXPECT_EQ(HumanDuration(59.4), "59 s");
}

TEST(ReportCharts, NiceBinsCoverEveryValueWithRoundWidths) {
  // 231 to 412 s in about 20 bins: 181 / 20 = 9.05 -> width 10, from 230, 19 bins to 420.
  const HistogramBins bins = NiceBins({231.0, 300.0, 412.0});
  EXPECT_DOUBLE_EQ(bins.width, 10.0);
  EXPECT_DOUBLE_EQ(bins.low, 230.0);
  EXPECT_EQ(bins.count, 19);
  const std::vector<int> counts = BinCounts({231.0, 300.0, 412.0}, bins);
  EXPECT_EQ(counts[0], 1);
  EXPECT_EQ(counts[7], 1);
  EXPECT_EQ(counts[18], 1);
  // One value only still gets a bin around it.
  const HistogramBins single = NiceBins({5.0});
  EXPECT_EQ(BinCounts({5.0}, single).at(0), 1);
}

TEST(CampaignReport, SeedRangesAreCompact) {
  EXPECT_EQ(SeedRanges({3, 1, 2, 7, 9, 10}), "1..3, 7, 9..10");
  EXPECT_EQ(SeedRanges({5}), "5");
  EXPECT_EQ(SeedRanges({}), "");
}

}  // namespace
}  // namespace talon::tools
