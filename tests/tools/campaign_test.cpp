// Campaigns (tools/campaign/): seed ranges, shards, run keys, the statistics against
// hand-computed values, runs.jsonl rows and merging, without flying; then one `talon
// campaign` of two short missions that is rerun, sharded and merged, and the command line's
// bad input (exit 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "talon_runner.hpp"
#include "test_files.hpp"
#include "tools/campaign/campaign_error.hpp"
#include "tools/campaign/campaign_report.hpp"
#include "tools/campaign/campaign_results.hpp"
#include "tools/campaign/campaign_statistics.hpp"
#include "tools/campaign/run_key.hpp"
#include "tools/campaign/run_log.hpp"
#include "tools/campaign/seed_range.hpp"
#include "tools/campaign/shard.hpp"
#include "tools/campaign/tree_aggregate.hpp"

namespace talon::tools {
namespace {

using talon::tools::test::Contains;

namespace fs = std::filesystem;
using test::CommandResult;
using test::ReadText;
using test::Talon;

std::string ErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const CampaignError& error) {
    return error.what();
  }
  return "(no error)";
}

fs::path FreshDir(const std::string& name) {
  return test::FreshTestDir("talon_campaign_test_" + name);
}

RunRow Row(const std::string& tree, std::uint64_t seed, const std::string& result,
           double last_pop_time_s, int attempts) {
  RunRow row;
  row.tree = tree;
  row.scenario = "s.xml";
  row.seed = seed;
  row.key = RunKey(tree, "s", seed, "test");
  row.talon_version = "test";
  row.summary.result = result;
  row.summary.last_pop_time_s = last_pop_time_s;
  row.summary.mission_time_s = last_pop_time_s + 10.0;
  row.summary.attempts = attempts;
  row.summary.false_approaches = 1;
  row.summary.geofence_interventions = 2;
  row.summary.crashes = result == "crash" ? 1 : 0;
  row.summary.wall_time_s = 1.5;
  return row;
}

TEST(SeedRange, ParsesAnInclusiveRange) {
  const SeedRange range = ParseSeedRange("3..7");
  EXPECT_EQ(range.Count(), 5u);
  EXPECT_EQ(range.Seeds(), (std::vector<std::uint64_t>{3, 4, 5, 6, 7}));
  EXPECT_EQ(ParseSeedRange("9..9").Seeds(), (std::vector<std::uint64_t>{9}));
}

TEST(SeedRange, BadTextIsAnErrorQuotingItAndTheExpectedForm) {
  EXPECT_TRUE(Contains(ErrorOf([] { ParseSeedRange("7..3"); }),
                       "bad seed range '7..3': the first seed is after the last"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseSeedRange("a..4"); }), "'a' is not a whole number"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseSeedRange("-1..4"); }), "'-1' is not a whole number"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseSeedRange("5"); }), "no '..'"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseSeedRange("1.."); }), "a bound is missing"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseSeedRange("1..99999999"); }), "more than"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseSeedRange("x"); }), "expected A..B"));
}

TEST(Shard, SharesAreContiguousCoverEverySeedOnceAndDifferByAtMostOne) {
  const std::vector<std::uint64_t> seeds = ParseSeedRange("1..10").Seeds();
  // floor((K-1) * 10 / 3) .. floor(K * 10 / 3): [0, 3), [3, 6), [6, 10).
  EXPECT_EQ(ParseShard("1/3").Share(seeds), (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(ParseShard("2/3").Share(seeds), (std::vector<std::uint64_t>{4, 5, 6}));
  EXPECT_EQ(ParseShard("3/3").Share(seeds), (std::vector<std::uint64_t>{7, 8, 9, 10}));
  EXPECT_EQ(ParseShard("1/1").Share(seeds), seeds);
}

TEST(Shard, OutOfRangeOrMalformedIsAnError) {
  EXPECT_TRUE(Contains(ErrorOf([] { ParseShard("3/2"); }), "shard 3 is out of range 1..2"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseShard("0/2"); }), "shard 0 is out of range 1..2"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseShard("1/0"); }), "N must be at least 1"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseShard("2"); }), "no '/'"));
  EXPECT_TRUE(Contains(ErrorOf([] { ParseShard("a/2"); }), "'a' is not a whole number"));
}

TEST(RunKey, Fnv1aMatchesThePublishedTestVectors) {
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(RunKey, EveryFieldChangesTheKeyAndFieldsDoNotRunTogether) {
  const std::string key = RunKey("tree", "scenario", 7, "0.1.0");
  EXPECT_EQ(key.size(), 16u);
  EXPECT_EQ(key, RunKey("tree", "scenario", 7, "0.1.0"));
  EXPECT_NE(key, RunKey("tree ", "scenario", 7, "0.1.0"));
  EXPECT_NE(key, RunKey("tree", "scenario2", 7, "0.1.0"));
  EXPECT_NE(key, RunKey("tree", "scenario", 8, "0.1.0"));
  EXPECT_NE(key, RunKey("tree", "scenario", 7, "0.1.1"));
  EXPECT_NE(RunKey("ab", "c", 1, "v"), RunKey("a", "bc", 1, "v"));
  // The detector: absent, the key is that of a campaign flown before it was keyed.
  EXPECT_EQ(key, RunKey("tree", "scenario", 7, "0.1.0", "", ""));
  EXPECT_NE(key, RunKey("tree", "scenario", 7, "0.1.0", "", "dnn:m.onnx\nbytes"));
  EXPECT_NE(RunKey("tree", "scenario", 7, "0.1.0", "x", ""),
            RunKey("tree", "scenario", 7, "0.1.0", "", "x"));
}

TEST(CampaignStatistics, WilsonIntervalMatchesHandComputedValues) {
  // 8 of 10, z = 1.959964, z^2 = 3.841459: centre = (0.8 + 0.192073) / 1.384146 = 0.716740,
  // half = 1.959964 / 1.384146 * sqrt(0.016 + 0.009604) = 0.226582: [0.490158, 0.943322].
  const ProportionInterval eight_of_ten = WilsonInterval(8, 10);
  EXPECT_NEAR(eight_of_ten.low, 0.490158, 1e-5);
  EXPECT_NEAR(eight_of_ten.high, 0.943322, 1e-5);
  // 0 of 10: [0, z^2 / n / (1 + z^2 / n)] = [0, 0.384146 / 1.384146] = [0, 0.277533].
  const ProportionInterval none = WilsonInterval(0, 10);
  EXPECT_NEAR(none.low, 0.0, 1e-12);
  EXPECT_NEAR(none.high, 0.277533, 1e-5);
  EXPECT_NEAR(WilsonInterval(10, 10).high, 1.0, 1e-12);
  EXPECT_NEAR(WilsonInterval(10, 10).low, 1.0 - 0.277533, 1e-5);
  EXPECT_EQ(WilsonInterval(0, 0).low, 0.0);
  EXPECT_EQ(WilsonInterval(0, 0).high, 1.0);
}

TEST(CampaignStatistics, QuantileInterpolatesBetweenOrderStatistics) {
  // Sorted 1 2 3 4: median h = 1.5 -> 2.5; 90th h = 2.7 -> 3 + 0.7 * 1 = 3.7.
  EXPECT_DOUBLE_EQ(*Quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(*Quantile({4, 1, 3, 2}, 0.9), 3.7);
  EXPECT_DOUBLE_EQ(*Quantile({5}, 0.9), 5.0);
  EXPECT_FALSE(Quantile({}, 0.5).has_value());
}

TEST(TreeAggregate, CountsEveryRunAndTimesOnlyTheSuccesses) {
  // Given tree a: successes at 100, 200, 300 s and a crash; tree b: one timeout.
  const std::vector<RunRow> rows = {
      Row("b.xml", 1, "timeout", -1, 9), Row("a.xml", 4, "crash", -1, 2),
      Row("a.xml", 1, "success", 300, 5), Row("a.xml", 2, "success", 100, 3),
      Row("a.xml", 3, "success", 200, 4)};

  const std::vector<TreeAggregate> aggregates = AggregateByTree(rows);

  ASSERT_EQ(aggregates.size(), 2u);
  const TreeAggregate& a = aggregates[0];
  EXPECT_EQ(a.tree, "a.xml");
  EXPECT_EQ(a.runs, 4);
  EXPECT_EQ(a.successes, 3);
  EXPECT_DOUBLE_EQ(a.success_rate, 0.75);
  EXPECT_NEAR(a.success_wilson95.low, WilsonInterval(3, 4).low, 1e-12);
  EXPECT_DOUBLE_EQ(*a.mission_time_median_s, 200.0);
  EXPECT_DOUBLE_EQ(*a.mission_time_p90_s, 280.0);  // h = 1.8: 200 + 0.8 * 100.
  EXPECT_DOUBLE_EQ(*a.attempts_median, 3.5);       // 2 3 4 5.
  EXPECT_EQ(a.false_approaches, 4);
  EXPECT_EQ(a.geofence_interventions, 8);
  EXPECT_EQ(a.crashes, 1);
  EXPECT_EQ(a.results.at("success"), 3);
  EXPECT_EQ(a.results.at("crash"), 1);
  EXPECT_EQ(aggregates[1].successes, 0);
  EXPECT_FALSE(aggregates[1].mission_time_median_s.has_value());
  EXPECT_TRUE(Contains(a.OneLine(), "a.xml: 3/4 success 75.0 %")) << a.OneLine();
}

RunRow TeamRow(std::uint64_t seed, double min_separation_m, int claim_conflicts) {
  RunRow row = Row("team.xml", seed, "success", 70, 6);
  MissionSummary& s = row.summary;
  s.uav_count = 3;
  s.min_separation_m = min_separation_m;
  s.claim_conflicts = claim_conflicts;
  s.messages_sent = 400;
  s.messages_lost = 360;
  for (int k = 0; k < 3; ++k) {
    UavSummary uav;
    uav.uav = k;
    uav.name = "uav" + std::to_string(k + 1);
    uav.balloons_popped = k;
    uav.separation_interventions = 10 * k;
    s.uavs.push_back(uav);
  }
  return row;
}

TEST(TreeAggregate, ATeamsRowsKeepItsSeparationAndClaimConflictsThroughRunsJsonl) {
  // Given: three team runs whose UAVs came within 6.5, 3.2 and 4.0 m, one with a conflict.
  const fs::path dir = FreshDir("team_rows");
  const std::string path = (dir / kRunsJsonl).string();
  {
    RunLog log(path);
    log.Append(TeamRow(1, 6.5, 0));
    log.Append(TeamRow(2, 3.2, 1));
    log.Append(TeamRow(3, 4.0, 0));
  }

  // When: they are read back, as a resumed or merged campaign reads them.
  const std::vector<RunRow> rows = ReadRunRows(path);

  // Then: the team's figures survive the file and the aggregate takes the least of them.
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(rows[1].SameOutcome(TeamRow(2, 3.2, 1)));
  EXPECT_EQ(rows[1].summary.uav_count, 3);
  EXPECT_DOUBLE_EQ(rows[1].summary.min_separation_m, 3.2);
  EXPECT_EQ(rows[1].summary.messages_lost, 360);
  ASSERT_EQ(rows[1].summary.uavs.size(), 3u);
  EXPECT_EQ(rows[1].summary.uavs[2].name, "uav3");
  EXPECT_EQ(rows[1].summary.uavs[2].separation_interventions, 20);
  const std::vector<TreeAggregate> aggregates = AggregateByTree(rows);
  ASSERT_EQ(aggregates.size(), 1u);
  ASSERT_TRUE(aggregates[0].least_separation_m.has_value());
  EXPECT_DOUBLE_EQ(*aggregates[0].least_separation_m, 3.2);
  EXPECT_EQ(aggregates[0].claim_conflicts, 1);
  EXPECT_TRUE(Contains(aggregates[0].OneLine(), "least separation 3.2 m, 1 claim conflicts"))
      << aggregates[0].OneLine();
  EXPECT_EQ(aggregates[0].ToJson()["least_separation_m"], 3.2);

  WriteCampaignResults(dir.string(), rows);
  EXPECT_TRUE(Contains(ReadText(dir / kRunsCsv), ",3,3.200,1\n")) << ReadText(dir / kRunsCsv);
  EXPECT_TRUE(
      Contains(ReadText(dir / kRunsCsv), "cause,uav_count,min_separation_m,claim_conflicts\n"));
  EXPECT_TRUE(Contains(ReadText(dir / "report.html"), "<th>least separation, m</th>"));
}

TEST(TreeAggregate, ASingleUavHasNoSeparationAndARowWithoutTeamFieldsIsOne) {
  const std::vector<TreeAggregate> aggregates =
      AggregateByTree({Row("a.xml", 1, "success", 100, 3)});
  EXPECT_FALSE(aggregates[0].least_separation_m.has_value());
  EXPECT_TRUE(aggregates[0].ToJson()["least_separation_m"].is_null());
  EXPECT_FALSE(Contains(aggregates[0].OneLine(), "separation"));
  EXPECT_EQ(aggregates[0].team_runs, 0);
  // A team run whose separation was not measured (-1) is a team run with none to show.
  RunRow unmeasured = TeamRow(4, -1.0, 2);
  const TreeAggregate team = AggregateByTree({unmeasured})[0];
  EXPECT_EQ(team.team_runs, 1);
  EXPECT_FALSE(team.least_separation_m.has_value());
  EXPECT_TRUE(Contains(team.OneLine(), "least separation -, 2 claim conflicts")) << team.OneLine();
  nlohmann::json old_team_row = TeamRow(1, 5.0, 0).ToJson();
  old_team_row.erase("uav_count");
  EXPECT_EQ(RunRowFromJson(old_team_row).summary.uav_count, 1);
  nlohmann::json damaged = TeamRow(1, 5.0, 0).ToJson();
  damaged["uavs"] = nlohmann::json::array({7});
  EXPECT_TRUE(Contains(ErrorOf([&] { RunRowFromJson(damaged); }), "\"uavs\" entry"));
}

TEST(RunLog, RowsComeBackAsWrittenAndADamagedLineIsNamed) {
  const fs::path dir = FreshDir("run_log");
  const std::string path = (dir / kRunsJsonl).string();
  {
    RunLog log(path);
    log.Append(Row("a.xml", 1, "success", 100, 3));
    log.Append(Row("a.xml", 2, "timeout", -1, 8));
  }
  const std::vector<RunRow> rows = ReadRunRows(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[0].SameOutcome(Row("a.xml", 1, "success", 100, 3)));
  EXPECT_EQ(rows[1].summary.result, "timeout");
  EXPECT_TRUE(ReadRunRows((dir / "missing.jsonl").string()).empty());

  // A partial last line, as a kill mid-write would leave, and a row missing a field.
  std::ofstream(path, std::ios::app) << "{\"key\": \"12\n";
  EXPECT_TRUE(Contains(ErrorOf([&] { ReadRunRows(path); }), path + ":3: damaged run row"));
  std::ofstream(path, std::ios::trunc) << "{\"key\": \"k\"}\n";
  EXPECT_TRUE(Contains(ErrorOf([&] { ReadRunRows(path); }),
                       path + ":1: damaged run row: no \"tree\" field"));
}

TEST(MergeRunFolders, KeepsADuplicateOnceAndRefusesConflicts) {
  const fs::path one = FreshDir("merge_one");
  const fs::path two = FreshDir("merge_two");
  WriteRunRows((one / kRunsJsonl).string(), {Row("a.xml", 1, "success", 100, 3)});
  RunRow again = Row("a.xml", 1, "success", 100, 3);
  again.summary.wall_time_s = 9.0;  // Another host's wall clock: still the same outcome.
  WriteRunRows((two / kRunsJsonl).string(), {again, Row("a.xml", 2, "crash", -1, 1)});

  EXPECT_EQ(MergeRunFolders({one.string(), two.string()}).size(), 2u);

  WriteRunRows((two / kRunsJsonl).string(), {Row("a.xml", 1, "timeout", -1, 3)});
  EXPECT_TRUE(Contains(ErrorOf([&] {
                         MergeRunFolders({one.string(), two.string()});
                       }),
                       "has different outcomes in " + one.string() + " and " + two.string()));

  RunRow other_version = Row("a.xml", 1, "success", 100, 3);
  other_version.key = "0000000000000000";
  WriteRunRows((two / kRunsJsonl).string(), {other_version});
  EXPECT_TRUE(Contains(ErrorOf([&] {
                         MergeRunFolders({one.string(), two.string()});
                       }),
                       "tree a.xml seed 1 was flown under two keys"));
  EXPECT_TRUE(Contains(ErrorOf([&] { MergeRunFolders({(one / "nope").string()}); }),
                       "not a campaign folder"));
}

TEST(CampaignResults, AggregateAndCsvDoNotDependOnTheRowsOrder) {
  const fs::path forward = FreshDir("results_forward");
  const fs::path backward = FreshDir("results_backward");
  std::vector<RunRow> rows = {Row("a.xml", 1, "success", 100, 3), Row("a.xml", 2, "crash", -1, 1),
                              Row("b.xml", 1, "success", 150, 4)};
  WriteCampaignResults(forward.string(), rows);
  std::reverse(rows.begin(), rows.end());
  rows[0].summary.wall_time_s = 7.0;
  WriteCampaignResults(backward.string(), rows);

  EXPECT_EQ(ReadText(forward / kAggregateJson), ReadText(backward / kAggregateJson));
  EXPECT_EQ(ReadText(forward / kRunsCsv), ReadText(backward / kRunsCsv));
  const nlohmann::json aggregate = nlohmann::json::parse(ReadText(forward / kAggregateJson));
  EXPECT_EQ(aggregate["trees"].size(), 2u);
  EXPECT_EQ(aggregate["trees"][0]["successes"], 1);
}

std::string Tree() {
  return std::string(TALON_TREES_DIR) + "/mbzirc_single.xml";
}
std::string Scenario() {
  return std::string(TALON_TOOLS_TEST_DATA) + "/run/one_balloon.xml";
}

std::string CampaignArgs(const fs::path& out, const std::string& extra) {
  return "campaign --tree " + Tree() + " --scenario " + Scenario() + " --seeds 1..2 --out " +
         out.string() + " " + extra;
}

TEST(TalonCampaign, BadInputExitsTwoWithTheReason) {
  const fs::path out = FreshDir("cli_bad");
  const CommandResult range =
      Talon("campaign --tree " + Tree() + " --scenario " + Scenario() + " --seeds 5..1");
  EXPECT_EQ(range.exit_code, 2) << range.output;
  EXPECT_TRUE(Contains(range.output, "bad seed range '5..1'")) << range.output;

  const CommandResult shard = Talon(CampaignArgs(out, "--shard 3/2"));
  EXPECT_EQ(shard.exit_code, 2) << shard.output;
  EXPECT_TRUE(Contains(shard.output, "shard 3 is out of range 1..2")) << shard.output;

  const CommandResult tree =
      Talon("campaign --tree no_such.xml --scenario " + Scenario() + " --seeds 1..2");
  EXPECT_EQ(tree.exit_code, 2) << tree.output;
  EXPECT_TRUE(Contains(tree.output, "no tree file 'no_such.xml'")) << tree.output;

  const CommandResult scenario =
      Talon("campaign --tree " + Tree() + " --scenario no_such.xml --seeds 1..2");
  EXPECT_EQ(scenario.exit_code, 2) << scenario.output;
  EXPECT_TRUE(Contains(scenario.output, "no scenario file 'no_such.xml'")) << scenario.output;

  std::ofstream(out / kRunsJsonl) << "not json\n";
  const CommandResult damaged = Talon(CampaignArgs(out, ""));
  EXPECT_EQ(damaged.exit_code, 2) << damaged.output;
  EXPECT_TRUE(Contains(damaged.output, (out / kRunsJsonl).string() + ":1: damaged run row"))
      << damaged.output;
}

TEST(TalonCampaign, FliesSkipsWhatIsDoneResumesAndShardsMergeToTheSameAggregate) {
  // Given a campaign of two seeds of the one-balloon fixture, two missions at once.
  const fs::path whole = FreshDir("cli_whole");
  const CommandResult first = Talon(CampaignArgs(whole, "-j 2"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_TRUE(Contains(first.output, "flying 2 in 2 worker processes")) << first.output;
  // Not a terminal: a plain progress line per run, with the rate and what is left.
  EXPECT_TRUE(Contains(first.output, "[1/2] mbzirc_single.xml seed ")) << first.output;
  EXPECT_TRUE(Contains(first.output, ": success ")) << first.output;
  EXPECT_TRUE(Contains(first.output, "; 50 %, ")) << first.output;
  EXPECT_TRUE(Contains(first.output, " runs/min, ETA ")) << first.output;
  EXPECT_TRUE(Contains(first.output, "[2/2] mbzirc_single.xml seed ")) << first.output;
  EXPECT_TRUE(Contains(first.output, "; 100 %, ")) << first.output;
  EXPECT_TRUE(Contains(first.output, "the missions' own wall times sum to")) << first.output;
  EXPECT_TRUE(fs::is_regular_file(whole / kReportHtml));
  EXPECT_FALSE(fs::exists(whole / "traces")) << "no failed run, no kept trace";
  EXPECT_TRUE(Contains(first.output, "mbzirc_single.xml: ")) << first.output;
  const std::vector<RunRow> rows = ReadRunRows((whole / kRunsJsonl).string());
  ASSERT_EQ(rows.size(), 2u);
  const nlohmann::json aggregate = nlohmann::json::parse(ReadText(whole / kAggregateJson));
  ASSERT_EQ(aggregate["trees"].size(), 1u);
  EXPECT_EQ(aggregate["trees"][0]["runs"], 2);
  EXPECT_EQ(aggregate["trees"][0]["tree"], Tree());

  // When it is run again, nothing is flown and the results stay the same.
  const CommandResult again = Talon(CampaignArgs(whole, "-j 2"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(Contains(again.output, "2 already in")) << again.output;
  EXPECT_TRUE(Contains(again.output, "flying 0 in")) << again.output;
  EXPECT_FALSE(Contains(again.output, "[1/")) << again.output;
  EXPECT_EQ(ReadRunRows((whole / kRunsJsonl).string()).size(), 2u);

  // When a campaign was interrupted after its first run, the rerun flies only the second.
  const std::string aggregate_text = ReadText(whole / kAggregateJson);
  const std::string runs_text = ReadText(whole / kRunsJsonl);
  std::ofstream(whole / kRunsJsonl, std::ios::trunc)
      << runs_text.substr(0, runs_text.find('\n') + 1);
  const CommandResult resumed = Talon(CampaignArgs(whole, "-j 2"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_TRUE(Contains(resumed.output, "1 already in")) << resumed.output;
  EXPECT_TRUE(Contains(resumed.output, "flying 1 in")) << resumed.output;
  EXPECT_EQ(ReadRunRows((whole / kRunsJsonl).string()).size(), 2u);
  EXPECT_EQ(ReadText(whole / kAggregateJson), aggregate_text);

  // When the seeds are split into two shards and merged, the merge equals the whole.
  const fs::path one = FreshDir("cli_shard1");
  const fs::path two = FreshDir("cli_shard2");
  const fs::path merged = FreshDir("cli_merged");
  ASSERT_EQ(Talon(CampaignArgs(one, "--shard 1/2")).exit_code, 0);
  ASSERT_EQ(Talon(CampaignArgs(two, "--shard 2/2")).exit_code, 0);
  EXPECT_EQ(ReadRunRows((one / kRunsJsonl).string()).size(), 1u);
  const CommandResult merge =
      Talon("campaign merge " + one.string() + " " + two.string() + " --out " + merged.string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_TRUE(Contains(merge.output, "merged 2 runs from 2 folders")) << merge.output;
  EXPECT_EQ(ReadText(merged / kAggregateJson), ReadText(whole / kAggregateJson));
  EXPECT_EQ(ReadText(merged / kRunsCsv), ReadText(whole / kRunsCsv));
  EXPECT_EQ(ReadText(merged / kReportHtml), ReadText(whole / kReportHtml));
}

TEST(TalonCampaign, UsageErrorsExitTwoWithCliElevensMessage) {
  const CommandResult merge = Talon("campaign merge");
  EXPECT_EQ(merge.exit_code, 2) << merge.output;
  EXPECT_TRUE(Contains(merge.output, "required")) << merge.output;

  const CommandResult unknown = Talon("campaign --tree " + Tree() + " --bogus");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_TRUE(Contains(unknown.output, "--bogus")) << unknown.output;

  const CommandResult jobs = Talon(CampaignArgs(FreshDir("cli_jobs"), "-j 0"));
  EXPECT_EQ(jobs.exit_code, 2) << jobs.output;

  const CommandResult keep = Talon(CampaignArgs(FreshDir("cli_keep"), "--keep-traces some"));
  EXPECT_EQ(keep.exit_code, 2) << keep.output;
  EXPECT_TRUE(Contains(keep.output, "expected failed or all")) << keep.output;

  const CommandResult missing = Talon("campaign --scenario " + Scenario() + " --seeds 1..2");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_TRUE(Contains(missing.output, "give at least one --tree FILE")) << missing.output;

  const CommandResult help = Talon("campaign --help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  EXPECT_TRUE(Contains(help.output, "--shard")) << help.output;
  EXPECT_TRUE(Contains(help.output, "merge")) << help.output;
}

TEST(TalonCampaign, TwoTreesWithOneFileNameAreRefused) {
  const fs::path dir = FreshDir("cli_same_name");
  fs::create_directories(dir / "copy");
  fs::copy_file(Tree(), dir / "copy" / "mbzirc_single.xml");
  const CommandResult same = Talon("campaign --tree " + Tree() + " --tree " +
                                   (dir / "copy" / "mbzirc_single.xml").string() + " --scenario " +
                                   Scenario() + " --seeds 1..2 --out " + (dir / "out").string());
  EXPECT_EQ(same.exit_code, 2) << same.output;
  EXPECT_TRUE(Contains(same.output, "have the same file name")) << same.output;
}

TEST(TalonCampaign, ATreeThatDoesNotLoadIsBadInputBeforeAnyFlight) {
  const fs::path dir = FreshDir("cli_bad_tree");
  const CommandResult bad =
      Talon("campaign --tree " + std::string(TALON_TOOLS_TEST_DATA) + "/typo_tree.xml --scenario " +
            Scenario() + " --seeds 1..2 --out " + (dir / "out").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_TRUE(Contains(bad.output, "does not load")) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "out" / kRunsJsonl));
}

}  // namespace
}  // namespace talon::tools
