#include "tools/viewer/perfetto_export.hpp"

#include <cmath>
#include <cstdint>
#include <map>

namespace talon::viewer {
namespace {

std::int64_t Microseconds(double t_s) {
  return std::llround(t_s * 1e6);
}

std::string Label(const TraceNode& node) {
  return node.name.empty() || node.name == node.type ? node.type : node.name;
}

void AddTrackNames(const TraceRun& run, nlohmann::json& events) {
  events.push_back({{"ph", "M"},
                    {"name", "process_name"},
                    {"pid", run.uav},
                    {"args", {{"name", "UAV " + std::to_string(run.uav)}}}});
  for (const TraceNode& node : run.nodes) {
    events.push_back({{"ph", "M"},
                      {"name", "thread_name"},
                      {"pid", run.uav},
                      {"tid", node.uid},
                      {"args", {{"name", node.path.empty() ? Label(node) : node.path}}}});
    // Threads in uid order are the tree in depth-first order, as the tree reads.
    events.push_back({{"ph", "M"},
                      {"name", "thread_sort_index"},
                      {"pid", run.uav},
                      {"tid", node.uid},
                      {"args", {{"sort_index", node.uid}}}});
  }
}

nlohmann::json RunningSpan(const TraceRun& run, const TraceNode& node, double from_s, double to_s,
                           bt::NodeStatus end) {
  return {{"ph", "X"},
          {"name", Label(node)},
          {"cat", node.type},
          {"pid", run.uav},
          {"tid", node.uid},
          {"ts", Microseconds(from_s)},
          {"dur", Microseconds(to_s) - Microseconds(from_s)},
          {"args", {{"type", node.type}, {"ended", bt::ToString(end)}}}};
}

void AddStatusEvents(const TraceRun& run, nlohmann::json& events) {
  std::map<int, double> running_since_s;
  for (const TraceTick& tick : run.ticks) {
    for (const StatusChange& change : tick.changes) {
      const TraceNode* node = run.FindNode(change.uid);
      if (node == nullptr) continue;
      if (change.to == bt::NodeStatus::kRunning) running_since_s[change.uid] = tick.t_s;
      if (change.from == bt::NodeStatus::kRunning && running_since_s.contains(change.uid)) {
        events.push_back(RunningSpan(run, *node, running_since_s[change.uid], tick.t_s, change.to));
        running_since_s.erase(change.uid);
      }
      if (change.to == bt::NodeStatus::kFailure) {
        events.push_back(
            {{"ph", "i"},
             {"s", "t"},
             {"name", Label(*node) + " FAILURE"},
             {"pid", run.uav},
             {"tid", node->uid},
             {"ts", Microseconds(tick.t_s)},
             {"args", change.reason.empty()
                          ? nlohmann::json{{"tick", tick.tick}}
                          : nlohmann::json{{"tick", tick.tick}, {"reason", change.reason}}}});
      }
    }
    for (const auto& [key, value] : tick.blackboard.items()) {
      if (!value.is_number() && !value.is_boolean()) continue;
      events.push_back(
          {{"ph", "C"},
           {"name", key},
           {"pid", run.uav},
           {"ts", Microseconds(tick.t_s)},
           {"args",
            {{"value", value.is_boolean() ? (value.get<bool>() ? 1 : 0) : value.get<double>()}}}});
    }
  }
  const double end_s = run.ticks.empty() ? 0.0 : run.ticks.back().t_s;
  for (const auto& [uid, since_s] : running_since_s) {
    events.push_back(
        RunningSpan(run, *run.FindNode(uid), since_s, end_s, bt::NodeStatus::kRunning));
  }
}

}  // namespace

nlohmann::json ToPerfetto(const Trace& trace) {
  nlohmann::json events = nlohmann::json::array();
  for (const TraceRun& run : trace.runs) {
    AddTrackNames(run, events);
    AddStatusEvents(run, events);
  }
  return {{"traceEvents", std::move(events)}, {"displayTimeUnit", "ms"}};
}

}  // namespace talon::viewer
