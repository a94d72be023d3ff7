#include "tools/campaign/progress_meter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace talon::tools {

double Progress::RunsPerMinute() const {
  if (done <= 0 || elapsed_s <= 0.0) return 0.0;
  return 60.0 * done / elapsed_s;
}

double Progress::EtaSeconds() const {
  if (done <= 0 || elapsed_s <= 0.0) return -1.0;
  return elapsed_s / done * std::max(0, total - done);
}

std::string HumanDuration(double seconds) {
  if (seconds < 0.0 || !std::isfinite(seconds)) return "?";
  const long whole = std::lround(seconds);
  char text[48];
  if (whole < 60) {
    std::snprintf(text, sizeof text, "%ld s", whole);
  } else if (whole < 3600) {
    std::snprintf(text, sizeof text, "%ld min %02ld s", whole / 60, whole % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld h %02ld min", whole / 3600, whole % 3600 / 60);
  }
  return text;
}

std::string ProgressSummary(const Progress& progress) {
  const int percent = progress.total > 0 ? 100 * progress.done / progress.total : 100;
  char text[160];
  std::snprintf(text, sizeof text, "%d/%d (%d %%), %.1f runs/min, ETA %s", progress.done,
                progress.total, percent, progress.RunsPerMinute(),
                HumanDuration(progress.EtaSeconds()).c_str());
  return text;
}

std::string PlainProgressLine(const Progress& progress, const std::string& what) {
  const int percent = progress.total > 0 ? 100 * progress.done / progress.total : 100;
  char text[128];
  std::snprintf(text, sizeof text, "; %d %%, %.1f runs/min, ETA %s", percent,
                progress.RunsPerMinute(), HumanDuration(progress.EtaSeconds()).c_str());
  return "[" + std::to_string(progress.done) + "/" + std::to_string(progress.total) + "] " + what +
         text;
}

std::string ProgressBar(const Progress& progress, int width) {
  const int filled =
      progress.total > 0 ? width * std::min(progress.done, progress.total) / progress.total : width;
  return "\r[" + std::string(filled, '#') + std::string(width - filled, '.') + "] " +
         ProgressSummary(progress) + "\033[K";
}

}  // namespace talon::tools
