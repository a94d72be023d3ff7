#include "tools/campaign/run_log.hpp"

#include <fstream>

#include "tools/campaign/campaign_error.hpp"

namespace talon::tools {

std::vector<RunRow> ReadRunRows(const std::string& path) {
  std::vector<RunRow> rows;
  std::ifstream in(path);
  if (!in) return rows;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    nlohmann::json object;
    try {
      object = nlohmann::json::parse(line);
    } catch (const nlohmann::json::parse_error& error) {
      throw CampaignError(where + "damaged run row, not JSON (" + error.what() +
                          "); a campaign killed while writing leaves a partial last line: "
                          "delete that line and rerun");
    }
    try {
      rows.push_back(RunRowFromJson(object));
    } catch (const CampaignError& error) {
      throw CampaignError(where + "damaged run row: " + error.what());
    }
  }
  return rows;
}

RunLog::RunLog(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "a")) {
  if (file_ == nullptr) throw CampaignError("cannot open '" + path + "' for appending");
}

RunLog::~RunLog() {
  if (file_ != nullptr) std::fclose(file_);
}

void RunLog::Append(const RunRow& row) {
  const std::string line = row.ToJson().dump() + "\n";
  const std::lock_guard lock(mutex_);
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0) {
    throw CampaignError("cannot write to '" + path_ + "'");
  }
}

}  // namespace talon::tools
