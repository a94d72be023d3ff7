#pragma once

#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "tools/campaign/run_row.hpp"

namespace talon::tools {

/// The rows of a runs.jsonl file, in file order; none when the file does not exist. Throws
/// CampaignError naming the file and line of the first damaged line (not JSON, or not a run
/// row); blank lines are skipped.
std::vector<RunRow> ReadRunRows(const std::string& path);

/// Appends finished runs to a runs.jsonl file, one JSON object per line, each written with
/// one write and flushed at once, so an interrupted campaign loses no finished run. Safe to
/// call from several worker threads.
class RunLog {
 public:
  /// Opens `path` for appending (creating it); throws CampaignError when it cannot.
  explicit RunLog(const std::string& path);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  void Append(const RunRow& row);

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
};

}  // namespace talon::tools
