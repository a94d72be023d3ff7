#pragma once

#include <string>
#include <vector>

#include "tools/campaign/run_row.hpp"

namespace talon::tools {

inline constexpr const char* kReportHtml = "report.html";

/// The campaign's report: one HTML file that needs nothing else (styles inline, charts as
/// inline SVG, no script; its Content-Security-Policy forbids every fetch) with the per-tree
/// aggregate table, the paired comparisons, a histogram of mission time per tree, success
/// rate against the scenario's mean wind, and a table seed by seed in which every failed run
/// has its one-line cause (RunCause) and links to its kept trace and viewer page under
/// DIR/traces/ when they exist. A function of the rows and the kept traces only, so it is the
/// same whatever -j or sharding was.
std::string MakeCampaignReport(const std::vector<RunRow>& rows, const std::string& dir);

/// "1..200", "1..3, 7, 9..10": sorted seeds as ranges.
std::string SeedRanges(std::vector<std::uint64_t> seeds);

}  // namespace talon::tools
