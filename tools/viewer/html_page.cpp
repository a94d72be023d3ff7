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
void AppendScriptSafe(std::string_view json, std::string& out) {
  for (const char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
}

// {"source": ..., "lines": [...]}: a line that is JSON goes in as it is, so the page parses a
// long trace once; any other line goes in as a string, for the page to report.
std::string EmbeddedTrace(const std::vector<std::string>& lines, const std::string& source) {
  const auto as_string = [](const std::string& text) {
    return nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  };
  std::string data = "{\"source\":";
  AppendScriptSafe(as_string(source), data);
  data += ",\"lines\":[";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) data += ",\n";
    const bool is_json = lines[i].find_first_not_of(" \t\r") != std::string::npos &&
                         nlohmann::json::accept(lines[i]);
    AppendScriptSafe(is_json ? lines[i] : as_string(lines[i]), data);
  }
  return data + "]}";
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
  std::string script;
  script.reserve(kTraceModelJs.size() + kViewJs.size() + 1);
  script += kTraceModelJs;
  script += '\n';
  script += kViewJs;
  return FillTemplate(kViewerHtml, {{"@TALON_TITLE@", EscapeHtml(source_name)},
                                    {"@TALON_CSS@", std::string(kViewerCss)},
                                    {"@TALON_TRACE@", EmbeddedTrace(trace_lines, source_name)},
                                    {"@TALON_SCRIPT@", script}});
}

}  // namespace talon::viewer
