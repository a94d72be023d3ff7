#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace talon::viewer {

/// No record the trace writer emits nests deeper than a few levels (a world record's polygons
/// are the deepest, at five). Deeper lines are refused before they are parsed: nlohmann's
/// parser is iterative, but copying, comparing and dumping a value recurse once per level.
inline constexpr int kMaxRecordNesting = 64;

/// True when `line` opens more than kMaxRecordNesting arrays or objects at once (brackets
/// inside strings do not count). Linear, and reads nothing but the text.
bool NestsTooDeeply(std::string_view line);

/// One line of a trace: its JSON, or a discarded value when it is not JSON or nests too deeply.
/// Every reader of trace lines (the C++ model and the page's columns) parses through this.
nlohmann::json ParseRecord(std::string_view line);

/// `record[key]` when `record` is an object holding a string there, else `fallback`. A field of
/// the wrong type reads as a missing one, never as nlohmann's type_error, which json::value
/// throws (`{"type":7}` ended `talon view` with a JSON library message, found by trace_fuzz).
std::string StringField(const nlohmann::json& record, std::string_view key,
                        std::string fallback = "");

}  // namespace talon::viewer
