#include "tools/campaign/campaign_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "bt/xml/palette_writer.hpp"
#include "tools/campaign/kept_traces.hpp"
#include "tools/campaign/paired_comparison.hpp"
#include "tools/campaign/report_charts.hpp"
#include "tools/campaign/run_cause.hpp"
#include "tools/campaign/tree_aggregate.hpp"

namespace talon::tools {
namespace {

namespace fs = std::filesystem;

/// Success rates are plotted per wind bin of this width.
constexpr double kWindBin_m_s = 0.5;

std::string Escape(const std::string& text) {
  return bt::EscapeXml(text);
}

std::string FileName(const std::string& path) {
  return fs::path(path).filename().string();
}

std::string Fixed(double value, const char* format = "%.1f") {
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string OrDash(const std::optional<double>& value, const char* format = "%.1f") {
  return value ? Fixed(*value, format) : "-";
}

constexpr const char* kStyle = R"(
body { font: 14px/1.4 sans-serif; margin: 1.5em; color: #222; max-width: 75em; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: right; vertical-align: top; }
th { background: #f0f0f0; } td.l, th.l { text-align: left; }
td.fail { background: #fdecea; text-align: left; } td.ok { text-align: left; }
p.verdict { font-weight: bold; } .charts { display: flex; flex-wrap: wrap; gap: 1em; }
figure { margin: 0; } figcaption { font-size: 12px; color: #555; }
)";

std::string Head(const std::vector<RunRow>& rows) {
  std::set<std::string> scenarios;
  std::set<std::string> versions;
  std::set<std::uint64_t> seeds;
  for (const RunRow& row : rows) {
    scenarios.insert(row.scenario);
    versions.insert(row.talon_version);
    seeds.insert(row.seed);
  }
  std::string joined_scenarios;
  for (const std::string& scenario : scenarios)
    joined_scenarios += (joined_scenarios.empty() ? "" : ", ") + scenario;
  std::string joined_versions;
  for (const std::string& version : versions)
    joined_versions += (joined_versions.empty() ? "" : ", ") + version;
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<!-- Nothing may be fetched: the report opens offline and leaks nothing. -->\n"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
      "style-src 'unsafe-inline'\">\n<title>Talon campaign: " +
      Escape(joined_scenarios) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  html += "<h1>Talon campaign</h1>\n<p>Scenario " + Escape(joined_scenarios) + ", seeds " +
          Escape(SeedRanges({seeds.begin(), seeds.end()})) + ", " + std::to_string(rows.size()) +
          " runs, Talon " + Escape(joined_versions) + ".</p>\n";
  return html;
}

std::string AggregateTable(const std::vector<TreeAggregate>& aggregates) {
  const bool any_team = std::any_of(aggregates.begin(), aggregates.end(),
                                    [](const auto& a) { return a.team_runs > 0; });
  std::string html =
      "<h2>Per tree</h2>\n<table>\n<tr><th class=\"l\">tree</th><th>runs</th><th>success</th>"
      "<th>rate</th><th>Wilson 95 %</th><th>time median, s</th><th>time p90, s</th>"
      "<th>attempts median</th><th>false approaches</th><th>geofence interventions</th>"
      "<th>geofence violations</th><th>crashes</th>";
  if (any_team) html += "<th>least separation, m</th><th>claim conflicts</th>";
  html += "<th class=\"l\">results</th></tr>\n";
  for (const TreeAggregate& a : aggregates) {
    std::string results;
    for (const auto& [result, count] : a.results)
      results += (results.empty() ? "" : ", ") + result + " " + std::to_string(count);
    html +=
        "<tr><td class=\"l\">" + Escape(a.tree) + "</td><td>" + std::to_string(a.runs) +
        "</td><td>" + std::to_string(a.successes) + "</td><td>" + Fixed(100.0 * a.success_rate) +
        " %</td><td>" + Fixed(100.0 * a.success_wilson95.low) + "-" +
        Fixed(100.0 * a.success_wilson95.high) + " %</td><td>" + OrDash(a.mission_time_median_s) +
        "</td><td>" + OrDash(a.mission_time_p90_s) + "</td><td>" + OrDash(a.attempts_median) +
        "</td><td>" + std::to_string(a.false_approaches) + "</td><td>" +
        std::to_string(a.geofence_interventions) + "</td><td>" +
        std::to_string(a.geofence_violations) + "</td><td>" + std::to_string(a.crashes) + "</td>";
    if (any_team) {
      html += "<td>" + OrDash(a.least_separation_m) + "</td><td>" +
              std::to_string(a.claim_conflicts) + "</td>";
    }
    html += "<td class=\"l\">" + Escape(results) + "</td></tr>\n";
  }
  return html + "</table>\n<p>Mission time is the last pop's, over the successful runs.</p>\n";
}

std::string ComparisonSection(const std::vector<PairedComparison>& comparisons) {
  if (comparisons.empty()) return "";
  std::string html = "<h2>Paired comparison (same seeds)</h2>\n";
  for (const PairedComparison& c : comparisons) {
    html += "<p class=\"verdict\">" + Escape(c.Verdict()) + "</p>\n<p>" + Escape(c.TimeLine()) +
            "</p>\n<table>\n<tr><th class=\"l\">A</th><th class=\"l\">B</th><th>paired seeds</th>"
            "<th>A better</th><th>B better</th><th>ties</th><th>only A succeeded</th>"
            "<th>only B succeeded</th><th>B - A success</th><th>exact McNemar p</th></tr>\n";
    html += "<tr><td class=\"l\">" + Escape(FileName(c.tree_a)) + "</td><td class=\"l\">" +
            Escape(FileName(c.tree_b)) + "</td><td>" + std::to_string(c.paired_seeds) +
            "</td><td>" + std::to_string(c.a_better) + "</td><td>" + std::to_string(c.b_better) +
            "</td><td>" + std::to_string(c.ties) + "</td><td>" + std::to_string(c.only_a_success) +
            "</td><td>" + std::to_string(c.only_b_success) + "</td><td>" +
            Fixed(100.0 * (c.success_rate_b - c.success_rate_a), "%+.1f") + " points</td><td>" +
            Fixed(c.mcnemar_p, "%.4g") + "</td></tr>\n</table>\n";
  }
  return html +
         "<p>A seed is won by the tree that popped every balloon when the other did not; of two "
         "successes, by the earlier last pop; of two failures, by more balloons popped.</p>\n";
}

std::map<std::string, std::vector<const RunRow*>> ByTree(const std::vector<RunRow>& rows) {
  std::map<std::string, std::vector<const RunRow*>> by_tree;
  for (const RunRow& row : rows)
    by_tree[row.tree].push_back(&row);
  return by_tree;
}

std::string HistogramSection(const std::vector<RunRow>& rows) {
  std::map<std::string, std::vector<double>> times_s;
  std::vector<double> all_s;
  for (const RunRow& row : rows) {
    if (row.summary.result != "success") continue;
    times_s[row.tree].push_back(row.summary.last_pop_time_s);
    all_s.push_back(row.summary.last_pop_time_s);
  }
  std::string html = "<h2>Mission time (last pop) of the successful runs</h2>\n";
  if (all_s.empty()) return html + "<p>No run succeeded.</p>\n";
  const HistogramBins bins = NiceBins(all_s);
  int max_count = 1;
  for (const auto& [tree, values] : times_s) {
    const std::vector<int> counts = BinCounts(values, bins);
    max_count = std::max(max_count, *std::max_element(counts.begin(), counts.end()));
  }
  html += "<div class=\"charts\">\n";
  for (const auto& [tree, values] : times_s) {
    html += "<figure>" + HistogramSvg(values, bins, max_count, "s") + "<figcaption>" +
            Escape(FileName(tree)) + ": " + std::to_string(values.size()) + " successes, bins of " +
            Fixed(bins.width, "%g") + " s</figcaption></figure>\n";
  }
  return html + "</div>\n";
}

std::string WindSection(const std::vector<RunRow>& rows) {
  std::vector<std::string> names;
  std::vector<std::vector<RatePoint>> series;
  std::set<double> winds;
  std::string table;
  for (const auto& [tree, tree_rows] : ByTree(rows)) {
    std::map<long, RatePoint> bins;
    for (const RunRow* row : tree_rows) {
      if (!row->wind_mean_speed_m_s) continue;
      const long bin = std::lround(*row->wind_mean_speed_m_s / kWindBin_m_s);
      RatePoint& point = bins[bin];
      point.wind_m_s = bin * kWindBin_m_s;
      ++point.runs;
      point.successes += row->summary.result == "success" ? 1 : 0;
      winds.insert(point.wind_m_s);
    }
    names.push_back(FileName(tree));
    series.emplace_back();
    for (const auto& [bin, point] : bins) {
      series.back().push_back(point);
      const ProportionInterval interval = WilsonInterval(point.successes, point.runs);
      table += "<tr><td class=\"l\">" + Escape(FileName(tree)) + "</td><td>" +
               Fixed(point.wind_m_s) + "</td><td>" + std::to_string(point.successes) + "/" +
               std::to_string(point.runs) + "</td><td>" +
               Fixed(100.0 * point.successes / point.runs) + " % (" + Fixed(100.0 * interval.low) +
               "-" + Fixed(100.0 * interval.high) + " %)</td></tr>\n";
    }
  }
  std::string html = "<h2>Success against wind</h2>\n";
  if (winds.empty()) return html + "<p>The runs do not record their wind.</p>\n";
  html += "<p>Mean wind speed of the scenario as loaded for each seed, in bins of " +
          Fixed(kWindBin_m_s) + " m/s; bars are Wilson 95 % intervals. Gusts come on top.";
  if (winds.size() == 1) {
    html +=
        " <b>The scenario's mean wind does not change with the seed (" + Fixed(*winds.begin()) +
        " m/s for every run), so this is one point per tree, not a trend</b>: for a trend, fly a "
        "campaign on each of several scenarios that differ in wind (merge refuses one tree "
        "and seed under two scenarios).";
  }
  html += "</p>\n" + RateAgainstWindSvg(names, series) +
          "\n<table>\n<tr><th class=\"l\">tree</th><th>wind, m/s</th><th>success</th>"
          "<th>rate (Wilson 95 %)</th></tr>\n" +
          table + "</table>\n";
  return html;
}

std::string RunCell(const RunRow& row, const std::string& dir) {
  const MissionSummary& s = row.summary;
  const std::string base = TraceBaseName(row.tree, row.seed);
  std::string links;
  if (fs::exists(fs::path(dir) / (base + ".html"))) {
    links += " <a href=\"" + Escape(base) + ".html\">view</a>";
  }
  if (fs::exists(fs::path(dir) / (base + ".jsonl"))) {
    links += " <a href=\"" + Escape(base) + ".jsonl\">trace</a>";
  }
  if (!RunFailed(row)) {
    return "<td class=\"ok\">success " + Fixed(s.last_pop_time_s) + " s" + links + "</td>";
  }
  const std::string trace_note = links.empty() ? " (no trace kept)" : links;
  return "<td class=\"fail\">" + Escape(s.result) + ": " + Escape(RunCause(row)) + trace_note +
         "</td>";
}

std::string SeedTable(const std::vector<RunRow>& rows, const std::string& dir) {
  const auto by_tree = ByTree(rows);
  std::map<std::uint64_t, std::map<std::string, const RunRow*>> by_seed;
  for (const RunRow& row : rows)
    by_seed[row.seed][row.tree] = &row;
  std::string html =
      "<h2>Runs, seed by seed</h2>\n<p>Failed runs give their cause and link to their kept trace "
      "(<code>talon view</code> page and JSON lines).</p>\n<table>\n<tr><th>seed</th>";
  for (const auto& [tree, tree_rows] : by_tree)
    html += "<th class=\"l\">" + Escape(FileName(tree)) + "</th>";
  html += "</tr>\n";
  for (const auto& [seed, trees] : by_seed) {
    html += "<tr><td>" + std::to_string(seed) + "</td>";
    for (const auto& [tree, tree_rows] : by_tree) {
      const auto found = trees.find(tree);
      html += found == trees.end() ? "<td>-</td>" : RunCell(*found->second, dir);
    }
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

}  // namespace

std::string SeedRanges(std::vector<std::uint64_t> seeds) {
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  std::string text;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1)
      ++j;
    if (!text.empty()) text += ", ";
    text += std::to_string(seeds[i]);
    if (j > i) text += ".." + std::to_string(seeds[j]);
    i = j + 1;
  }
  return text;
}

std::string MakeCampaignReport(const std::vector<RunRow>& rows, const std::string& dir) {
  const std::vector<RunRow> sorted = SortedRows(rows);
  return Head(sorted) + AggregateTable(AggregateByTree(sorted)) +
         ComparisonSection(CompareTrees(sorted)) + HistogramSection(sorted) + WindSection(sorted) +
         SeedTable(sorted, dir) + "</body>\n</html>\n";
}

}  // namespace talon::tools
