#pragma once

#include <string>
#include <vector>

#include "tools/viewer/frame_page_data.hpp"

namespace talon::viewer {

/// The viewer page for a trace: one HTML file with the page's stylesheet and scripts inline
/// and the trace embedded column-wise (trace_columns.hpp), so it opens offline in any browser
/// and quickly. The page checks the records itself and says which lines are damaged.
/// `source_name` is shown in the page's title and messages; `frames` is the trace's kept
/// frames (FramesForPage), none by default.
std::string MakeViewerPage(const std::vector<std::string>& trace_lines,
                           const std::string& source_name, const PageFrames& frames = {});

}  // namespace talon::viewer
