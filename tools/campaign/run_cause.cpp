#include "tools/campaign/run_cause.hpp"

#include <cstdio>

namespace talon::tools {
namespace {

template <typename... Values>
std::string Format(const char* format, Values... values) {
  char text[160];
  std::snprintf(text, sizeof text, format, values...);
  return text;
}

std::string ResultCause(const MissionSummary& s) {
  const int left = s.balloons_total - s.balloons_popped;
  if (s.result == "success") return "";
  if (s.result == "timeout") {
    return Format("timeout at %.1f s with %d of %d balloons left", s.mission_time_s, left,
                  s.balloons_total);
  }
  if (s.result == "crash") {
    return Format("UAV crash at %.1f s (%d of %d popped)", s.mission_time_s, s.balloons_popped,
                  s.balloons_total);
  }
  if (s.result == "tree_failure") {
    std::string cause = "tree failure";
    if (!s.failed_node.empty()) cause += " at " + s.failed_node;
    if (!s.failure_message.empty()) cause += ": " + s.failure_message;
    return cause +
           Format(" (%.1f s, %d of %d balloons left)", s.mission_time_s, left, s.balloons_total);
  }
  if (s.result == "incomplete") {
    return Format("tree finished at %.1f s with %d of %d balloons left", s.mission_time_s, left,
                  s.balloons_total);
  }
  if (s.result == kWorkerCrash) return "worker process crashed: " + s.failure_message;
  if (s.result == kWorkerError) return "worker process stopped on an error: " + s.failure_message;
  return s.result;
}

}  // namespace

bool RunFailed(const RunRow& row) {
  return row.summary.result != "success" || row.summary.geofence_violations > 0;
}

std::string RunCause(const RunRow& row) {
  const MissionSummary& s = row.summary;
  std::string cause = ResultCause(s);
  if (s.geofence_violations > 0) {
    if (!cause.empty()) cause += "; ";
    cause += Format("%d geofence violations (max %.1f m out)", s.geofence_violations,
                    s.max_fence_excursion_m);
  }
  return cause;
}

}  // namespace talon::tools
