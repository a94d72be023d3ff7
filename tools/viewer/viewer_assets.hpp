#pragma once

#include <string_view>

namespace talon::viewer {

// The page's source files, embedded at build time by embed_assets.cmake (viewer_assets.cpp
// in the build directory): the HTML template, its stylesheet and its script modules.
extern const std::string_view kViewerHtml;
extern const std::string_view kViewerCss;
extern const std::string_view kTraceColumnsJs;
extern const std::string_view kTraceModelJs;
extern const std::string_view kFrameModelJs;
extern const std::string_view kCameraPanelJs;
extern const std::string_view kViewJs;

}  // namespace talon::viewer
