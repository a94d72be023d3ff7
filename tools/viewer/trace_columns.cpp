#include "tools/viewer/trace_columns.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string_view>
#include <unordered_map>

#include "tools/viewer/trace_record.hpp"

namespace talon::viewer {
namespace {

using nlohmann::json;
using Values = std::vector<const json*>;

// A tuple longer than this is stored as one list, not one column per position.
constexpr std::size_t kMaxTupleLength = 8;
constexpr std::array<std::string_view, 5> kStatuses = {"IDLE", "RUNNING", "SUCCESS", "FAILURE",
                                                       "SKIPPED"};

class Strings {
 public:
  std::size_t Of(const std::string& text) {
    const auto [at, added] = index_.try_emplace(text, list_.size());
    if (added) list_.push_back(text);
    return at->second;
  }
  json& List() { return list_; }

 private:
  std::unordered_map<std::string, std::size_t> index_;
  json list_ = json::array();
};

json EncodeColumn(const Values& values, Strings& strings);

bool AllOf(const Values& values, bool (json::*is)() const noexcept) {
  return std::all_of(values.begin(), values.end(), [is](const json* v) { return (v->*is)(); });
}

// Lengths of arrays: one number when they are all alike, since most tuples and points are.
void AddLengths(const Values& arrays, json& column) {
  json lengths = json::array();
  for (const json* array : arrays)
    lengths.push_back(array->size());
  const bool uniform = std::all_of(lengths.begin(), lengths.end(),
                                   [&](const json& n) { return n == lengths.front(); });
  if (uniform && !lengths.empty()) {
    column["w"] = lengths.front();
  } else {
    column["len"] = std::move(lengths);
  }
}

json EncodeArrays(const Values& arrays, Strings& strings) {
  Values elements;
  std::size_t longest = 0;
  for (const json* array : arrays) {
    longest = std::max(longest, array->size());
    for (const json& element : *array)
      elements.push_back(&element);
  }
  json column = {{"k", "l"}};
  AddLengths(arrays, column);
  json encoded = EncodeColumn(elements, strings);
  if (encoded["k"] != "j" || longest > kMaxTupleLength) {
    column["e"] = std::move(encoded);
    return column;
  }
  // Mixed elements ([uid, "FROM", "TO"]) are alike position by position.
  column["k"] = "p";
  column["at"] = json::array();
  for (std::size_t i = 0; i < longest; ++i) {
    Values at;
    for (const json* array : arrays) {
      if (array->size() > i) at.push_back(&(*array)[i]);
    }
    column["at"].push_back(EncodeColumn(at, strings));
  }
  return column;
}

// Of `rows` (ascending, below `n`), and the others: whichever list is shorter, under `one` or
// `other`, into `into`.
void AddShorterList(const std::vector<std::size_t>& rows, std::size_t n, const char* one,
                    const char* other, json& into) {
  json listed = rows;
  json others = json::array();
  for (std::size_t row = 0, i = 0; row < n; ++row) {
    if (i < rows.size() && rows[i] == row) {
      ++i;
    } else {
      others.push_back(row);
    }
  }
  if (listed.size() <= others.size()) {
    into[one] = std::move(listed);
  } else {
    into[other] = std::move(others);
  }
}

json EncodeObjects(const Values& objects, Strings& strings) {
  std::vector<std::string> names;  // in order of first appearance
  std::map<std::string, std::pair<Values, std::vector<std::size_t>>> fields;
  for (std::size_t row = 0; row < objects.size(); ++row) {
    for (const auto& [name, value] : objects[row]->items()) {
      auto [at, added] = fields.try_emplace(name);
      if (added) names.push_back(name);
      at->second.first.push_back(&value);
      at->second.second.push_back(row);
    }
  }
  json column = {{"k", "o"}, {"n", objects.size()}, {"f", json::array()}};
  for (const std::string& name : names) {
    const auto& [values, rows] = fields[name];
    json presence = json::object();
    // A rare key lists the rows it is in, a usual one those it is not in.
    if (rows.size() < objects.size()) AddShorterList(rows, objects.size(), "has", "miss", presence);
    // A list or object equal to the one before it is stored once: most ticks tick the same nodes
    // with the same changes as the last, and most snapshots keep the beliefs and search areas.
    Values kept;
    std::vector<std::size_t> repeats;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i > 0 && values[i]->is_structured() && *values[i] == *values[i - 1]) {
        repeats.push_back(i);
      } else {
        kept.push_back(values[i]);
      }
    }
    if (!repeats.empty()) AddShorterList(repeats, values.size(), "same", "fresh", presence);
    json field = json::array({name, EncodeColumn(kept, strings)});
    if (!presence.empty()) field.push_back(std::move(presence));
    column["f"].push_back(std::move(field));
  }
  return column;
}

json EncodeColumn(const Values& values, Strings& strings) {
  if (values.empty()) return {{"k", "o"}, {"n", 0}, {"f", json::array()}};
  const bool scalars = !values.front()->is_structured();
  if (scalars && std::all_of(values.begin(), values.end(),
                             [&](const json* v) { return *v == *values.front(); })) {
    return {{"k", "c"}, {"v", *values.front()}};
  }
  json out = json::array();
  if (AllOf(values, &json::is_number)) {
    for (const json* v : values)
      out.push_back(*v);
    return {{"k", "n"}, {"v", std::move(out)}};
  }
  if (AllOf(values, &json::is_string)) {
    for (const json* v : values)
      out.push_back(strings.Of(v->get_ref<const std::string&>()));
    return {{"k", "s"}, {"v", std::move(out)}};
  }
  if (AllOf(values, &json::is_boolean)) {
    for (const json* v : values)
      out.push_back(v->get<bool>() ? 1 : 0);
    return {{"k", "b"}, {"v", std::move(out)}};
  }
  if (AllOf(values, &json::is_object)) return EncodeObjects(values, strings);
  if (AllOf(values, &json::is_array)) return EncodeArrays(values, strings);
  for (const json* v : values)
    out.push_back(*v);
  return {{"k", "j"}, {"v", std::move(out)}};
}

// Number.isInteger, as the page reads "uav" and "tick".
std::optional<std::int64_t> Integer(const json& record, const char* key) {
  const auto found = record.find(key);
  if (found == record.end() || !found->is_number()) return std::nullopt;
  const double value = found->get<double>();
  // Beyond 2^63 the cast is undefined (and past 2^53 a double is not an exact integer).
  constexpr double kLimit = 9007199254740992.0;  // 2^53, Number.MAX_SAFE_INTEGER + 1
  if (!std::isfinite(value) || std::floor(value) != value || std::abs(value) > kLimit) {
    return std::nullopt;
  }
  return static_cast<std::int64_t>(value);
}

bool IsStatus(const json& value) {
  return value.is_string() && std::find(kStatuses.begin(), kStatuses.end(),
                                        value.get_ref<const std::string&>()) != kStatuses.end();
}

// The page's checks of a tick record (trace_model.mjs, tickProblem): one that fails them stays
// a raw line, so the page reports it as it would have.
bool TickPassesChecks(const json& record) {
  const auto t = record.find("t");
  const auto ticked = record.find("ticked");
  const auto changes = record.find("changes");
  if (!Integer(record, "tick") || t == record.end() || !t->is_number() || ticked == record.end() ||
      !ticked->is_array() || changes == record.end() || !changes->is_array()) {
    return false;
  }
  return std::all_of(changes->begin(), changes->end(), [](const json& change) {
    return change.is_array() && change.size() >= 3 && IsStatus(change[1]) && IsStatus(change[2]);
  });
}

}  // namespace

json EncodeTraceColumns(const std::vector<std::string>& lines, const std::string& source) {
  std::vector<json> parsed(lines.size());
  json raw = json::array();
  std::map<std::int64_t, Values> runs;
  Values world;
  std::map<std::int64_t, bool> has_header;
  bool seen_header = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t\r") == std::string::npos) continue;
    json& record = parsed[i];
    record = ParseRecord(lines[i]);
    const std::size_t line = i + 1;
    if (record.is_discarded()) {
      raw.push_back(json::array({line, lines[i]}));
      continue;
    }
    const std::string type =
        record.is_object() && record.contains("type") && record["type"].is_string()
            ? record["type"].get<std::string>()
            : "";
    const std::int64_t uav = record.is_object() ? Integer(record, "uav").value_or(0) : 0;
    // Before the first header every line is the page's to judge (it must be the header).
    if (seen_header && type == "tick" && has_header[uav] && TickPassesChecks(record)) {
      runs[uav].push_back(&record);
    } else if (seen_header && type == "world" && record.contains("t") && record["t"].is_number()) {
      world.push_back(&record);
    } else if (seen_header && type == "frame") {
      continue;  // the page has them, with their images, apart (frame_page_data.hpp)
    } else {
      raw.push_back(json::array({line, record}));
    }
    if (type == "header") seen_header = has_header[uav] = true;
  }
  Strings strings;
  json encoded_runs = json::array();
  for (const auto& [uav, ticks] : runs) {
    encoded_runs.push_back({{"uav", uav}, {"ticks", EncodeColumn(ticks, strings)}});
  }
  json encoded_world = EncodeColumn(world, strings);
  return {{"encoding", "talon-columns"},
          {"version", 1},
          {"source", source},
          {"strings", std::move(strings.List())},
          {"raw", std::move(raw)},
          {"runs", std::move(encoded_runs)},
          {"world", std::move(encoded_world)}};
}

}  // namespace talon::viewer
