// Fuzzes the trace reader of `talon view` and `talon trace export` (viewer::ReadTrace), then
// what those verbs make of a trace it accepts: the page's column-wise encoding, the Perfetto
// export, per UAV the Groot2 .btlog and the terminal views, and the kept frames' records. A
// TraceFormatError is the expected rejection of a bad header; damaged tick lines are skipped by
// design. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "tools/viewer/btlog_export.hpp"
#include "tools/viewer/frame_index.hpp"
#include "tools/viewer/perfetto_export.hpp"
#include "tools/viewer/trace_columns.hpp"
#include "tools/viewer/trace_file.hpp"
#include "tools/viewer/tty_view.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::istringstream in(text);
  talon::viewer::Trace trace;
  try {
    trace = talon::viewer::ReadTrace(in, "fuzz.jsonl");
  } catch (const talon::viewer::TraceFormatError&) {
    return 0;  // `talon view` refuses the file before it writes anything
  }
  // `talon view` embeds the lines of a trace ReadTrace accepted (view_verb.cpp).
  std::vector<std::string> lines;
  std::istringstream line_stream(text);
  for (std::string line; std::getline(line_stream, line);)
    lines.push_back(line);
  talon::viewer::EncodeTraceColumns(lines, "fuzz.jsonl");
  talon::viewer::ToPerfetto(trace);
  for (const talon::viewer::TraceRun& run : trace.runs) {
    talon::viewer::ToBtlog(run);
    talon::viewer::PrintRunAt(run, run.ticks.empty() ? 0 : run.ticks.size() - 1, false);
    talon::viewer::PrintNodeChanges(run, run.Root(), 0.0);
  }
  // The kept frames' records, as `talon view --tty --at` reads them (no sidecar is opened).
  const talon::viewer::FrameIndex frames = talon::viewer::ReadFrameIndex(lines, "fuzz.jsonl");
  for (const talon::viewer::TraceRun& run : trace.runs) {
    if (const talon::frames::FrameRecord* frame = frames.Nearest(run.uav, 1.0)) {
      talon::viewer::DescribeFrame(*frame);
    }
  }
  return 0;
}
