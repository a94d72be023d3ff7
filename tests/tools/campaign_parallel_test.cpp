// A campaign spread by GNU parallel (Debian's `parallel`), as the README shows for several
// hosts: two shards run as two jobs, merged, equal the campaign run in one go.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "talon_runner.hpp"
#include "test_files.hpp"
#include "tools/campaign/campaign_report.hpp"
#include "tools/campaign/campaign_results.hpp"

namespace talon::tools {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::ReadText;
using test::Talon;

TEST(TalonCampaign, ShardsRunByGnuParallelMergeToTheUnshardedResult) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "GNU parallel is not installed (Debian package parallel; tools/setup)";
  }
  const fs::path dir = test::FreshTestDir("talon_campaign_parallel_test");
  const std::string campaign = std::string("campaign --tree ") + TALON_TREES_DIR +
                               "/mbzirc_single.xml --tree " + TALON_TREES_DIR +
                               "/sweep_then_intercept.xml --scenario " + TALON_TOOLS_TEST_DATA +
                               "/run/one_balloon.xml --seeds 1..2 --keep-traces all";

  // Given the campaign run in one go, two workers at once, keeping every trace.
  const CommandResult whole = Talon(campaign + " -j 2 --out " + (dir / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_NE(whole.output.find("mbzirc_single.xml vs sweep_then_intercept.xml on 2 seeds"),
            std::string::npos)
      << whole.output;

  // When GNU parallel runs its two shards as two jobs, one worker each, and they are merged.
  const std::string jobs = "parallel --halt now,fail=1 -j 2 " + std::string(TALON_EXECUTABLE) +
                           " " + campaign + " --shard {}/2 --out " + (dir / "shards").string() +
                           "/{} ::: 1 2 >" + (dir / "parallel.log").string() + " 2>&1";
  ASSERT_EQ(std::system(jobs.c_str()), 0) << ReadText(dir / "parallel.log");
  const CommandResult merge =
      Talon("campaign merge " + (dir / "shards/1").string() + " " + (dir / "shards/2").string() +
            " --out " + (dir / "merged").string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;

  // Then the merged results, comparison and report are those of the whole campaign.
  for (const char* file : {kAggregateJson, kRunsCsv, kReportHtml}) {
    EXPECT_EQ(ReadText(dir / "merged" / file), ReadText(dir / "whole" / file)) << file;
  }
  EXPECT_NE(ReadText(dir / "merged" / kAggregateJson).find("\"mcnemar_exact_p\""),
            std::string::npos);
  // The shards' kept traces came along, so the merged report's links lead somewhere.
  for (const char* trace : {"mbzirc_single-1.jsonl", "mbzirc_single-2.html",
                            "sweep_then_intercept-1.html", "sweep_then_intercept-2.jsonl"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / "merged" / "traces" / trace)) << trace;
  }
  EXPECT_NE(ReadText(dir / "merged" / kReportHtml).find("href=\"traces/mbzirc_single-2.html\""),
            std::string::npos);
}

}  // namespace
}  // namespace talon::tools
