#include "tools/viewer/html_page.hpp"

#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "tools/viewer/viewer_assets.hpp"

namespace talon::viewer {
namespace {

std::string EscapeHtml(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

// JSON inside <script> ends at the first "</script": a '<' can only stand inside a JSON
// string, where "\u003c" means the same, so none is left for the HTML parser to see.
std::string ScriptSafeJson(const nlohmann::json& value) {
  const std::string json = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string safe;
  safe.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      safe += "\\u003c";
    } else {
      safe += c;
    }
  }
  return safe;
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
                           const std::string& source_name) {
  const nlohmann::json data = {{"source", source_name}, {"lines", trace_lines}};
  std::string script;
  script.reserve(kTraceModelJs.size() + kViewJs.size() + 1);
  script += kTraceModelJs;
  script += '\n';
  script += kViewJs;
  return FillTemplate(kViewerHtml, {{"@TALON_TITLE@", EscapeHtml(source_name)},
                                    {"@TALON_CSS@", std::string(kViewerCss)},
                                    {"@TALON_TRACE@", ScriptSafeJson(data)},
                                    {"@TALON_SCRIPT@", script}});
}

}  // namespace talon::viewer
