#pragma once

#include <string>
#include <vector>

#include "tools/frames/frame_record.hpp"

namespace talon::viewer {

/// A trace's kept frames (tools/frames/README.md): where its sidecar is and every frame
/// record, sorted by UAV then exposure time.
struct FrameIndex {
  std::string sidecar_name;  ///< as the header names it; empty when the trace keeps no frames
  std::string sidecar_path;  ///< resolved beside the trace
  std::vector<frames::FrameRecord> records;
  /// Frame records that could not be read (`file:line: why`), skipped.
  std::vector<std::string> problems;
  /// The frames_capped events' texts.
  std::vector<std::string> notes;

  bool empty() const { return records.empty(); }
  /// UAV `uav`'s frame nearest mission time t_s, or null when it has none.
  const frames::FrameRecord* Nearest(int uav, double t_s) const;
};

/// The frames of a trace read as lines; `trace_path` finds the sidecar and names lines.
FrameIndex ReadFrameIndex(const std::vector<std::string>& lines, const std::string& trace_path);

/// "frame t=12.300 s (UAV 0), 2 detections: green 0.93 [x y w h] ...", one line per box, as
/// `talon view --tty --at` prints it.
std::string DescribeFrame(const frames::FrameRecord& record);

}  // namespace talon::viewer
