#pragma once

#include <string>
#include <vector>

namespace talon::viewer {

/// The viewer page for a trace: one HTML file with the page's stylesheet and scripts inline
/// and the trace's lines embedded as JSON, so it opens offline in any browser. The page
/// parses and checks the lines itself and says which are damaged.
/// `source_name` is shown in the page's title and messages.
std::string MakeViewerPage(const std::vector<std::string>& trace_lines,
                           const std::string& source_name);

}  // namespace talon::viewer
