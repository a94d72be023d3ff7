#include "tools/campaign/kept_traces.hpp"

#include <filesystem>
#include <fstream>

#include "tools/campaign/campaign_error.hpp"
#include "tools/campaign/run_cause.hpp"
#include "tools/viewer/html_page.hpp"

namespace talon::tools {
namespace {

namespace fs = std::filesystem;

void WriteViewerPage(const fs::path& trace, const fs::path& page) {
  std::vector<std::string> lines;
  {
    std::ifstream in(trace);
    for (std::string line; std::getline(in, line);)
      lines.push_back(std::move(line));
  }
  if (lines.empty()) return;
  std::ofstream out(page, std::ios::binary | std::ios::trunc);
  out << viewer::MakeViewerPage(lines, trace.filename().string());
  if (!out) throw CampaignError("cannot write the viewer page '" + page.string() + "'");
}

}  // namespace

KeepTraces ParseKeepTraces(const std::string& text) {
  if (text == "failed") return KeepTraces::kFailed;
  if (text == "all") return KeepTraces::kAll;
  throw CampaignError("--keep-traces '" + text + "': expected failed or all");
}

std::string TraceBaseName(const std::string& tree, std::uint64_t seed) {
  return std::string(kTracesFolder) + "/" + fs::path(tree).stem().string() + "-" +
         std::to_string(seed);
}

void KeepOrDropTrace(const std::string& dir, const RunRow& row, const std::string& temporary_trace,
                     KeepTraces keep) {
  std::error_code error;
  if (!fs::exists(temporary_trace, error)) return;
  if (keep == KeepTraces::kFailed && !RunFailed(row)) {
    fs::remove(temporary_trace, error);
    return;
  }
  const fs::path base = fs::path(dir) / TraceBaseName(row.tree, row.seed);
  fs::create_directories(base.parent_path(), error);
  const fs::path trace = base.string() + ".jsonl";
  fs::rename(temporary_trace, trace, error);
  if (error) {
    throw CampaignError("cannot keep the trace '" + trace.string() + "': " + error.message());
  }
  // A worker that crashed leaves a trace cut short: kept for reading, but no page.
  if (row.summary.result != kWorkerCrash) WriteViewerPage(trace, base.string() + ".html");
}

void CopyKeptTraces(const std::vector<std::string>& from_dirs, const std::string& to_dir) {
  const fs::path to = fs::path(to_dir) / kTracesFolder;
  for (const std::string& dir : from_dirs) {
    const fs::path from = fs::path(dir) / kTracesFolder;
    std::error_code error;
    if (!fs::is_directory(from, error) || fs::equivalent(from, to, error)) continue;
    fs::create_directories(to, error);
    for (const fs::directory_entry& entry : fs::directory_iterator(from)) {
      const fs::path target = to / entry.path().filename();
      if (!entry.is_regular_file() || fs::exists(target)) continue;
      fs::copy_file(entry.path(), target, error);
      if (error) {
        throw CampaignError("cannot copy the trace '" + entry.path().string() + "' to '" +
                            target.string() + "': " + error.message());
      }
    }
  }
}

}  // namespace talon::tools
