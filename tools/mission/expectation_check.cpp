#include "tools/mission/expectation_check.hpp"

#include <cstdio>

namespace talon::tools {
namespace {

/// "%g" drops the trailing zeros a limit written as "360" would otherwise gain.
std::string Limit(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

/// Measured times have the tenth of a second the summary line prints.
std::string Seconds(double value_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", value_s);
  return text;
}

std::string Count(int count, const std::string& singular, const std::string& plural) {
  return std::to_string(count) + " " + (count == 1 ? singular : plural);
}

/// The sentences for one `<expect>` element, without its file:line.
std::vector<std::string> FailedChecks(const MissionSummary& summary,
                                      const sim::ExpectationSpec& expect) {
  std::vector<std::string> failed;
  const auto at_most = [&](const std::optional<int>& limit, int measured, const char* singular,
                           const char* plural) {
    if (limit && measured > *limit) {
      failed.push_back("expected at most " + Count(*limit, singular, plural) + ", got " +
                       std::to_string(measured));
    }
  };
  if (expect.result && summary.result != *expect.result) {
    failed.push_back("expected result " + *expect.result + ", got " + summary.result);
  }
  if (expect.balloons_popped_min && summary.balloons_popped < *expect.balloons_popped_min) {
    failed.push_back("expected at least " +
                     Count(*expect.balloons_popped_min, "balloon", "balloons") + " popped, got " +
                     std::to_string(summary.balloons_popped) + " of " +
                     std::to_string(summary.balloons_total));
  }
  if (expect.all_popped_by_s) {
    const std::string expected =
        "expected all balloons popped by " + Limit(*expect.all_popped_by_s) + " s";
    if (summary.balloons_popped < summary.balloons_total) {
      failed.push_back(expected + ": " + std::to_string(summary.balloons_popped) + " of " +
                       std::to_string(summary.balloons_total) + " popped");
    } else if (summary.last_pop_time_s > *expect.all_popped_by_s) {
      failed.push_back(expected + ": last pop at " + Seconds(summary.last_pop_time_s));
    }
  }
  const auto at_least = [&](const std::optional<int>& limit, int measured, const char* singular,
                            const char* plural) {
    if (limit && measured < *limit) {
      failed.push_back("expected at least " + Count(*limit, singular, plural) + ", got " +
                       std::to_string(measured));
    }
  };
  at_least(expect.min_attempts, summary.attempts, "attempt", "attempts");
  at_most(expect.max_attempts, summary.attempts, "attempt", "attempts");
  at_least(expect.min_spike_misses, summary.spike_misses, "spike miss", "spike misses");
  at_most(expect.max_false_approaches, summary.false_approaches, "false approach",
          "false approaches");
  at_most(expect.max_distractor_approaches, summary.distractor_approaches,
          "approach at a distractor", "approaches at a distractor");
  at_most(expect.max_geofence_violations, summary.geofence_violations, "geofence violation",
          "geofence violations");
  at_most(expect.max_crashes, summary.crashes, "crash", "crashes");
  if (expect.max_mission_time_s && summary.mission_time_s > *expect.max_mission_time_s) {
    failed.push_back("expected the mission to end by " + Limit(*expect.max_mission_time_s) +
                     " s: it ended at " + Seconds(summary.mission_time_s));
  }
  if (expect.min_separation_m && summary.min_separation_m < *expect.min_separation_m) {
    char text[96];
    std::snprintf(text, sizeof text, "expected UAVs at least %s m apart, got %.2f m",
                  Limit(*expect.min_separation_m).c_str(), summary.min_separation_m);
    failed.push_back(text);
  }
  at_most(expect.max_claim_conflicts, summary.claim_conflicts, "claim conflict", "claim conflicts");
  if (expect.min_handovers && summary.handovers < *expect.min_handovers) {
    failed.push_back("expected at least " +
                     Count(*expect.min_handovers, "hand-over", "hand-overs") + ", got " +
                     std::to_string(summary.handovers));
  }
  return failed;
}

}  // namespace

std::vector<std::string> CheckExpectations(const MissionSummary& summary,
                                           const std::vector<sim::ExpectationSpec>& expectations,
                                           const std::string& source_path) {
  std::vector<std::string> failed;
  for (const sim::ExpectationSpec& expect : expectations) {
    const std::string where = source_path + ":" + std::to_string(expect.line) + ": ";
    for (const std::string& sentence : FailedChecks(summary, expect)) {
      failed.push_back(where + sentence);
    }
  }
  return failed;
}

}  // namespace talon::tools
