#pragma once

#include <string>

namespace talon::tools {

/// How far a campaign is: runs done of the total, and the wall time it took so far. The
/// campaign is the one place that reads the wall clock (for this and the rows' wall_time_s);
/// these functions take it as an argument, so their text is testable.
struct Progress {
  int done = 0;
  int total = 0;
  double elapsed_s = 0.0;

  /// Runs per minute so far; 0 before any is done.
  double RunsPerMinute() const;
  /// Seconds left at the rate so far; negative when unknown (nothing done yet).
  double EtaSeconds() const;
};

/// A duration for people: "45 s", "12 min 05 s", "2 h 07 min"; "?" when negative.
std::string HumanDuration(double seconds);

/// "3/10 (30 %), 4.0 runs/min, ETA 1 min 45 s": the tail of a plain progress line.
std::string ProgressSummary(const Progress& progress);

/// A plain progress line, one per finished run when stderr is not a terminal (a log file, CI,
/// a cluster job): "[3/10] mbzirc_single.xml seed 2: success 45.1 s; 30 %, 4.0 runs/min, ETA
/// 1 min 45 s", `what` being the middle part.
std::string PlainProgressLine(const Progress& progress, const std::string& what);

/// The terminal form, redrawn in place on stderr: "\r[#######.............] " followed by
/// ProgressSummary and a clear-to-end-of-line, `width` characters of bar.
std::string ProgressBar(const Progress& progress, int width = 30);

}  // namespace talon::tools
