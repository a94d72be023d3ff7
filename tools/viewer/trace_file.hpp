#pragma once

#include <cstdint>
#include <istream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "bt/core/node_status.hpp"

namespace talon::viewer {

/// The file is not a talon-trace, or of a version this build does not read.
class TraceFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One node as the trace's header lists it.
struct TraceNode {
  int uid = 0;
  std::string name;
  std::string path;
  std::string type;
  std::string kind;
  nlohmann::json ports = nlohmann::json::object();
  std::vector<int> children;
  int parent_uid = -1;
};

struct StatusChange {
  int uid = 0;
  bt::NodeStatus from = bt::NodeStatus::kIdle;
  bt::NodeStatus to = bt::NodeStatus::kIdle;
  std::string reason;
};

struct TraceTick {
  std::int64_t tick = 0;
  double t_s = 0.0;
  std::vector<int> ticked;
  std::vector<StatusChange> changes;
  nlohmann::json blackboard = nlohmann::json::object();
};

/// One UAV's tree and ticks: a header and the tick records that carry its "uav" number.
struct TraceRun {
  int uav = 0;
  nlohmann::json header;
  std::vector<TraceNode> nodes;
  /// uid -> position in `nodes`; made with them (LinkTraceTree), so lookups stay linear in all.
  std::unordered_map<int, std::size_t> index_of_uid;
  std::vector<TraceTick> ticks;

  const TraceNode* FindNode(int uid) const;
  const TraceNode& Root() const;
  /// A node by uid, name or path ("mission/hunt/search"); null when none matches.
  const TraceNode* FindNode(const std::string& uid_name_or_path) const;
  /// The tick index shown at mission time t: the last tick at or before it (0 before the first).
  std::size_t TickIndexAt(double t_s) const;
};

/// Every run in a trace file, and the lines that could not be read (1-based, with why).
/// World snapshots, events and unknown record types are not kept: the page reads them itself.
struct Trace {
  std::vector<TraceRun> runs;
  std::vector<std::string> problems;

  const TraceRun* FindRun(int uav) const;
};

inline constexpr std::string_view kTraceFormat = "talon-trace";
inline constexpr int kTraceVersion = 1;

/// Throws TraceFormatError unless `header` is a talon-trace header of a version we read.
void CheckHeader(const nlohmann::json& header);

/// Reads a trace; `name` is for messages. Throws TraceFormatError (`name:line: why`) when the
/// first record is not a known header or any header is damaged (not one tree: see
/// LinkTraceTree); damaged tick and other lines are skipped and listed in `problems`.
Trace ReadTrace(std::istream& in, const std::string& name);
Trace ReadTraceFile(const std::string& path);

}  // namespace talon::viewer
