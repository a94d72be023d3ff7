#include "tools/viewer/trace_file.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include "tools/viewer/trace_record.hpp"
#include "tools/viewer/trace_tree_shape.hpp"

namespace talon::viewer {
namespace {

/// A JSON whole number that fits Integer; anything else (a float such as 1e114, whose
/// conversion is undefined, a string, a number out of range) is a damaged record.
template <typename Integer>
Integer WholeNumber(const nlohmann::json& value) {
  if (value.is_number_unsigned()) {
    const auto number = value.get<std::uint64_t>();
    if (number <= static_cast<std::uint64_t>(std::numeric_limits<Integer>::max()))
      return static_cast<Integer>(number);
  } else if (value.is_number_integer()) {
    const auto number = value.get<std::int64_t>();
    if (number >= static_cast<std::int64_t>(std::numeric_limits<Integer>::min()) &&
        number <= static_cast<std::int64_t>(std::numeric_limits<Integer>::max()))
      return static_cast<Integer>(number);
  }
  throw std::invalid_argument("not a whole number in range: " + value.dump());
}

std::vector<int> WholeNumbers(const nlohmann::json& values) {
  if (!values.is_array()) throw std::invalid_argument("not a list: " + values.dump());
  std::vector<int> numbers;
  numbers.reserve(values.size());
  for (const nlohmann::json& value : values)
    numbers.push_back(WholeNumber<int>(value));
  return numbers;
}

int UavOf(const nlohmann::json& record) {
  const auto uav = record.find("uav");
  return uav != record.end() && uav->is_number_integer() ? WholeNumber<int>(*uav) : 0;
}

bt::NodeStatus StatusFrom(const nlohmann::json& text) {
  const auto status =
      text.is_string() ? bt::ParseNodeStatus(text.get<std::string>()) : std::nullopt;
  if (!status) throw std::invalid_argument("not a status: " + text.dump());
  return *status;
}

TraceNode NodeFrom(const nlohmann::json& node) {
  TraceNode parsed;
  parsed.uid = WholeNumber<int>(node.at("uid"));
  parsed.name = node.value("name", "");
  parsed.path = node.value("path", "");
  parsed.type = node.value("type", "");
  parsed.kind = node.value("kind", "");
  parsed.ports = node.value("ports", nlohmann::json::object());
  if (const auto children = node.find("children"); children != node.end())
    parsed.children = WholeNumbers(*children);
  return parsed;
}

TraceRun RunFrom(const nlohmann::json& header) {
  TraceRun run;
  run.uav = UavOf(header);
  run.header = header;
  for (const nlohmann::json& node : header.at("nodes"))
    run.nodes.push_back(NodeFrom(node));
  LinkTraceTree(run);
  return run;
}

// A header that cannot be read is fatal, not a skipped line: every tick after it refers to its
// nodes, and none of them could be shown.
TraceRun HeaderRunFrom(const nlohmann::json& header, const std::string& prefix) {
  try {
    CheckHeader(header);
    return RunFrom(header);
  } catch (const TraceFormatError& error) {
    throw TraceFormatError(prefix + error.what());
  } catch (const std::exception& error) {
    throw TraceFormatError(prefix + "a damaged header record (" + error.what() + ")");
  }
}

TraceTick TickFrom(const nlohmann::json& record) {
  TraceTick tick;
  tick.tick = WholeNumber<std::int64_t>(record.at("tick"));
  tick.t_s = record.at("t").get<double>();
  tick.ticked = WholeNumbers(record.at("ticked"));
  for (const nlohmann::json& change : record.at("changes")) {
    StatusChange parsed;
    parsed.uid = WholeNumber<int>(change.at(0));
    parsed.from = StatusFrom(change.at(1));
    parsed.to = StatusFrom(change.at(2));
    if (change.size() > 3 && change.at(3).is_string())
      parsed.reason = change.at(3).get<std::string>();
    tick.changes.push_back(std::move(parsed));
  }
  tick.blackboard = record.value("bb", nlohmann::json::object());
  return tick;
}

std::string LinePrefix(const std::string& name, int line) {
  return name + ":" + std::to_string(line) + ": ";
}

}  // namespace

const TraceNode* TraceRun::FindNode(int uid) const {
  const auto found = index_of_uid.find(uid);
  return found == index_of_uid.end() ? nullptr : &nodes[found->second];
}

const TraceNode& TraceRun::Root() const {
  for (const TraceNode& node : nodes) {
    if (node.parent_uid < 0) return node;
  }
  return nodes.front();
}

const TraceNode* TraceRun::FindNode(const std::string& uid_name_or_path) const {
  for (const TraceNode& node : nodes) {
    if (node.path == uid_name_or_path) return &node;
  }
  for (const TraceNode& node : nodes) {
    if (node.name == uid_name_or_path || std::to_string(node.uid) == uid_name_or_path) return &node;
  }
  return nullptr;
}

std::size_t TraceRun::TickIndexAt(double t_s) const {
  const auto after = std::upper_bound(ticks.begin(), ticks.end(), t_s,
                                      [](double t, const TraceTick& tick) { return t < tick.t_s; });
  return after == ticks.begin() ? 0 : static_cast<std::size_t>(after - ticks.begin()) - 1;
}

const TraceRun* Trace::FindRun(int uav) const {
  for (const TraceRun& run : runs) {
    if (run.uav == uav) return &run;
  }
  return nullptr;
}

void CheckHeader(const nlohmann::json& header) {
  if (StringField(header, "type") != "header" || StringField(header, "format") != kTraceFormat) {
    throw TraceFormatError(
        "not a talon-trace: the first line must be a header record with "
        "\"format\":\"talon-trace\"");
  }
  const nlohmann::json version = header.value("version", nlohmann::json());
  if (version != kTraceVersion) {
    throw TraceFormatError("talon-trace version " + version.dump() +
                           " is not one this talon reads (it reads version " +
                           std::to_string(kTraceVersion) + ")");
  }
  if (!header.contains("nodes") || !header["nodes"].is_array() || header["nodes"].empty()) {
    throw TraceFormatError("the header lists no nodes");
  }
}

Trace ReadTrace(std::istream& in, const std::string& name) {
  Trace trace;
  std::string text;
  int line = 0;
  bool saw_header = false;
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    const bool too_deep = NestsTooDeeply(text);
    nlohmann::json record = ParseRecord(text);
    if (!saw_header) {
      if (too_deep) {
        throw TraceFormatError(LinePrefix(name, line) +
                               "not a talon-trace: the line nests deeper " + "than " +
                               std::to_string(kMaxRecordNesting) + " levels");
      }
      if (record.is_discarded()) {
        throw TraceFormatError(LinePrefix(name, line) + "not a talon-trace: the line is not JSON");
      }
      try {
        CheckHeader(record);
      } catch (const TraceFormatError& error) {
        throw TraceFormatError(LinePrefix(name, line) + error.what());
      }
    }
    if (record.is_discarded() || !record.is_object()) {
      trace.problems.push_back(
          LinePrefix(name, line) +
          (too_deep ? "nests deeper than " + std::to_string(kMaxRecordNesting) + " levels"
                    : std::string("not a JSON object")));
      continue;
    }
    if (record.contains("type") && !record["type"].is_string()) {
      trace.problems.push_back(LinePrefix(name, line) + "a record whose \"type\" is not a string");
      continue;
    }
    const std::string type = StringField(record, "type");
    try {
      if (type == "header") {
        if (trace.FindRun(UavOf(record)) != nullptr) {
          trace.problems.push_back(LinePrefix(name, line) + "a second header for UAV " +
                                   std::to_string(UavOf(record)));
          continue;
        }
        trace.runs.push_back(HeaderRunFrom(record, LinePrefix(name, line)));
        saw_header = true;
      } else if (type == "tick") {
        const int uav = UavOf(record);
        const auto run = std::find_if(trace.runs.begin(), trace.runs.end(),
                                      [uav](const TraceRun& r) { return r.uav == uav; });
        if (run == trace.runs.end()) {
          trace.problems.push_back(LinePrefix(name, line) + "a tick for UAV " +
                                   std::to_string(UavOf(record)) + ", which has no header");
          continue;
        }
        run->ticks.push_back(TickFrom(record));
      }
      // World snapshots, events, errors and newer record types are the page's to read.
    } catch (const TraceFormatError&) {
      throw;
    } catch (const std::exception& error) {
      trace.problems.push_back(LinePrefix(name, line) + "a damaged " + type + " record (" +
                               error.what() + ")");
    }
  }
  if (!saw_header) throw TraceFormatError(name + ": the trace is empty");
  return trace;
}

Trace ReadTraceFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TraceFormatError("cannot read '" + path + "'");
  return ReadTrace(in, path);
}

}  // namespace talon::viewer
