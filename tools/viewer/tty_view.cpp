#include "tools/viewer/tty_view.hpp"

#include <sstream>

#include "bt/trace/tree_printer.hpp"
#include "tools/viewer/trace_statuses.hpp"

namespace talon::viewer {
namespace {

std::string Label(const TraceNode& node) {
  return node.name.empty() || node.name == node.type ? node.type
                                                     : node.type + " '" + node.name + "'";
}

std::string FailureReason(const TraceRun& run, std::size_t k, int uid) {
  if (run.ticks.empty()) return "";
  std::string reason;
  for (const StatusChange& change : run.ticks[std::min(k, run.ticks.size() - 1)].changes) {
    if (change.uid == uid && change.to == bt::NodeStatus::kFailure) reason = change.reason;
  }
  return reason;
}

void PrintNode(const TraceRun& run, const TraceNode& node, int depth,
               const std::map<int, NodeDisplay>& display, std::size_t k, bool colour,
               std::ostringstream& out) {
  const NodeDisplay shown = display.at(node.uid);
  out << std::string(static_cast<std::size_t>(depth) * 4, ' ');
  if (colour) out << bt::StatusColour(shown.status);
  out << '[' << bt::StatusMark(shown.status) << "] " << Label(node);
  const std::string reason =
      shown.status == bt::NodeStatus::kFailure ? FailureReason(run, k, node.uid) : std::string();
  if (!reason.empty()) out << " (" << reason << ")";
  if (colour) out << "\033[0m";
  if (shown.ticked) out << "  <";
  out << '\n';
  for (const int child : node.children) {
    if (const TraceNode* found = run.FindNode(child)) {
      PrintNode(run, *found, depth + 1, display, k, colour, out);
    }
  }
}

}  // namespace

std::string PrintRunAt(const TraceRun& run, std::size_t k, bool colour) {
  std::ostringstream out;
  out << "UAV " << run.uav;
  if (run.ticks.empty()) {
    out << "  no ticks\n";
  } else {
    const TraceTick& tick = run.ticks[std::min(k, run.ticks.size() - 1)];
    const NodeDisplay root = DisplayAt(run, k).at(run.Root().uid);
    out << "  tick " << tick.tick << "  t=" << tick.t_s << " s  root " << bt::ToString(root.status)
        << '\n';
  }
  PrintNode(run, run.Root(), 0, DisplayAt(run, k), k, colour, out);
  return out.str();
}

std::string PrintNodeChanges(const TraceRun& run, const TraceNode& node, double from_s) {
  std::ostringstream out;
  int count = 0;
  for (const TraceTick& tick : run.ticks) {
    if (tick.t_s < from_s) continue;
    for (const StatusChange& change : tick.changes) {
      if (change.uid != node.uid) continue;
      out << "tick " << tick.tick << "  t=" << tick.t_s << " s  " << bt::ToString(change.from)
          << " -> " << bt::ToString(change.to);
      if (!change.reason.empty()) out << "  (" << change.reason << ")";
      out << '\n';
      ++count;
    }
  }
  if (count == 0) out << Label(node) << " does not change status after t=" << from_s << " s\n";
  return out.str();
}

}  // namespace talon::viewer
