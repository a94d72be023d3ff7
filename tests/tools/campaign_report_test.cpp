// The campaign report (tools/campaign/campaign_report): one self-contained HTML page with the
// aggregate, the comparison, histograms, success against wind and the per-seed table whose
// failed runs link to their kept traces. Built from rows in code, without flying.
#include "tools/campaign/campaign_report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test_files.hpp"
#include "tools/campaign/kept_traces.hpp"

namespace talon::tools {
namespace {

using talon::tools::test::Contains;

namespace fs = std::filesystem;

RunRow Row(const std::string& tree, std::uint64_t seed, const std::string& result,
           double wind_m_s) {
  RunRow row;
  row.tree = tree;
  row.scenario = "mbzirc2020.xml";
  row.seed = seed;
  row.talon_version = "test";
  row.wind_mean_speed_m_s = wind_m_s;
  row.summary.result = result;
  row.summary.balloons_total = 5;
  row.summary.balloons_popped = result == "success" ? 5 : 3;
  row.summary.last_pop_time_s = result == "success" ? 200.0 + seed : 150.0;
  row.summary.mission_time_s = result == "timeout" ? 900.0 : 260.0;
  return row;
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = test::FreshTestDir("talon_campaign_report_test_" + name);
  fs::create_directories(dir / kTracesFolder);
  return dir;
}

TEST(CampaignReport, IsOneOfflinePageWithTablesChartsAndLinksToFailedRunsTraces) {
  // Given two trees on three seeds, b failing seed 2 with its trace kept, at one wind speed.
  const fs::path dir = FreshDir("links");
  std::ofstream(dir / (TraceBaseName("trees/b.xml", 2) + ".jsonl")) << "{}\n";
  std::ofstream(dir / (TraceBaseName("trees/b.xml", 2) + ".html")) << "<html></html>\n";
  const std::vector<RunRow> rows = {
      Row("trees/a.xml", 1, "success", 3.0), Row("trees/a.xml", 2, "success", 3.0),
      Row("trees/a.xml", 3, "success", 3.0), Row("trees/b.xml", 1, "success", 3.0),
      Row("trees/b.xml", 2, "timeout", 3.0), Row("trees/b.xml", 3, "crash", 3.0)};

  const std::string html = MakeCampaignReport(rows, dir.string());

  // Self-contained: a CSP that forbids every fetch, no script, nothing referenced outside.
  EXPECT_TRUE(Contains(html, "content=\"default-src 'none'; style-src 'unsafe-inline'\""));
  EXPECT_FALSE(Contains(html, "<script"));
  EXPECT_FALSE(Contains(html, "src="));
  EXPECT_FALSE(Contains(html, "<link"));
  EXPECT_TRUE(Contains(html, "seeds 1..3, 6 runs"));
  // The aggregate, the comparison verdict, a histogram per tree and the wind chart.
  EXPECT_TRUE(Contains(html, "<td class=\"l\">trees/a.xml</td><td>3</td><td>3</td><td>100.0 %"));
  EXPECT_TRUE(Contains(html, "no significant difference in success between a.xml and b.xml"));
  std::size_t svgs = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
    ++svgs;
  EXPECT_EQ(svgs, 3u);  // Two histograms, one wind chart.
  EXPECT_TRUE(Contains(html, "does not change with the seed (3.0 m/s for every run)"));
  // The failed run with a kept trace links to it; the one without says so.
  EXPECT_TRUE(Contains(html,
                       "timeout: timeout at 900.0 s with 2 of 5 balloons left <a "
                       "href=\"traces/b-2.html\">view</a> <a href=\"traces/b-2.jsonl\">"
                       "trace</a>"))
      << html;
  EXPECT_TRUE(Contains(html, "crash: UAV crash at 260.0 s (3 of 5 popped) (no trace kept)"));
  EXPECT_TRUE(Contains(html, "<td class=\"ok\">success 201.0 s</td>"));
}

TEST(CampaignReport, PlotsOnePointPerWindBinWhenTheWindVaries) {
  const fs::path dir = FreshDir("wind");
  const std::vector<RunRow> rows = {Row("a.xml", 1, "success", 1.1),
                                    Row("a.xml", 2, "timeout", 0.9),
                                    Row("a.xml", 3, "success", 4.0)};
  const std::string html = MakeCampaignReport(rows, dir.string());
  EXPECT_FALSE(Contains(html, "does not change with the seed"));
  // 1.1 and 0.9 m/s share the 1.0 bin: 1 of 2; 4.0 m/s: 1 of 1.
  EXPECT_TRUE(Contains(html, "<td>1.0</td><td>1/2</td><td>50.0 %")) << html;
  EXPECT_TRUE(Contains(html, "<td>4.0</td><td>1/1</td><td>100.0 %")) << html;
}

}  // namespace
}  // namespace talon::tools
