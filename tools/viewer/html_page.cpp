#include "tools/viewer/html_page.hpp"

#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "bt/xml/palette_writer.hpp"
#include "tools/viewer/trace_columns.hpp"
#include "tools/viewer/viewer_assets.hpp"

namespace talon::viewer {
namespace {

// JSON inside <script> ends at the first "</script": a '<' can only stand inside a JSON
// string, where "\u003c" means the same, so none is left for the HTML parser to see.
void AppendScriptSafe(std::string_view json, std::string& out) {
  for (const char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
}

// The page's modules go into one inline script, where they share a scope: their imports of
// one another (which the tests need) would be fetches, which the page must never make. A classic
// script, not a module, with their exports unmarked: a module waits for the whole page to be
// parsed, and the kept frames' images after it (megabytes) would hold the tree back.
void AppendModule(std::string_view module, std::string& out) {
  std::size_t at = 0;
  while (at < module.size()) {
    std::size_t end = module.find('\n', at);
    end = end == std::string_view::npos ? module.size() : end + 1;
    std::string_view line = module.substr(at, end - at);
    if (line.starts_with("export ")) line.remove_prefix(7);
    if (!(line.starts_with("import ") && line.find(" from './") != std::string_view::npos)) {
      out += line;
    }
    at = end;
  }
  out += '\n';
}

// One pass over the template, so a value that happens to contain a marker stays as it is.
std::string FillTemplate(std::string_view page, const std::map<std::string, std::string>& values) {
  std::string filled;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = page.find('@', at);
    const std::size_t close = open == std::string_view::npos ? open : page.find('@', open + 1);
    if (close == std::string_view::npos) break;
    const auto value = values.find(std::string(page.substr(open, close - open + 1)));
    if (value == values.end()) {
      filled += page.substr(at, close - at);
      at = close;
      continue;
    }
    filled += page.substr(at, open - at);
    filled += value->second;
    at = close + 1;
  }
  filled += page.substr(at);
  return filled;
}

}  // namespace

std::string MakeViewerPage(const std::vector<std::string>& trace_lines,
                           const std::string& source_name, const PageFrames& frames) {
  std::string script;
  for (const std::string_view module :
       {kTraceColumnsJs, kTraceModelJs, kFrameModelJs, kCameraPanelJs, kViewJs}) {
    AppendModule(module, script);
  }
  std::string trace;
  AppendScriptSafe(EncodeTraceColumns(trace_lines, source_name)
                       .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                   trace);
  std::string frame_data;
  AppendScriptSafe(frames.meta.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                   frame_data);
  std::string frame_images;
  for (std::size_t k = 0; k < frames.images.size(); ++k) {
    // Base64 holds no '<': nothing to escape.
    frame_images += "<script type=\"text/plain\" id=\"frame-image-" + std::to_string(k) + "\">";
    frame_images += frames.images[k];
    frame_images += "</script>\n";
  }
  return FillTemplate(kViewerHtml, {{"@TALON_TITLE@", bt::EscapeXml(source_name)},
                                    {"@TALON_CSS@", std::string(kViewerCss)},
                                    {"@TALON_TRACE@", trace},
                                    {"@TALON_FRAMES@", frame_data},
                                    {"@TALON_FRAME_IMAGES@", frame_images},
                                    // Files beside the page only when it keeps its frames there.
                                    {"@TALON_IMG_SRC@",
                                     frames.meta.is_object() && frames.meta.contains("images_dir")
                                         ? "data: file: 'self'"
                                         : "data:"},
                                    {"@TALON_SCRIPT@", script}});
}

}  // namespace talon::viewer
