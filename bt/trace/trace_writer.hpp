#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "bt/core/tree.hpp"

namespace talon::bt {

/// Writes a Talon trace: JSON, one object a line (see bt/README.md, "The trace").
/// The first line describes the run (format, version, the tree's XML, every node with uid,
/// path, type, kind, ports and children); each tick then adds a line with the nodes ticked,
/// every status change in order and the blackboard entries written. Callers may add their
/// own records (world snapshots) with WriteRecord.
class TraceWriter : public TreeObserver {
 public:
  static constexpr std::string_view kFormat = "talon-trace";
  static constexpr int kVersion = 1;

  /// `run`: extra fields for the header (the scenario, the seed, ...). `stamp`: fields added
  /// to every line this writer writes itself (header, ticks, errors), so that the trees of
  /// several vehicles can share one trace ({"uav": 2}). Writes the header.
  TraceWriter(std::ostream& out, Tree& tree, nlohmann::json run = nlohmann::json::object(),
              nlohmann::json stamp = nlohmann::json::object());
  ~TraceWriter() override;
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  /// Writes a caller's record as it is (no stamp).
  void WriteRecord(const nlohmann::json& record);

  void OnStatusChange(const TreeNode& node, NodeStatus previous, NodeStatus next,
                      double time_s) override;
  void OnTickEnd(std::int64_t tick, double time_s, NodeStatus root_status) override;
  void OnError(const TickError& error, double time_s) override;
  bool WantsTickedNodes() const override { return true; }

  /// The header the constructor wrote, for tools that build traces in memory.
  static nlohmann::json Header(const Tree& tree, const nlohmann::json& run);

 private:
  void WriteOwn(nlohmann::json record);

  std::ostream& out_;
  Tree& tree_;
  nlohmann::json stamp_;
  WriteLog write_log_;
  nlohmann::json changes_ = nlohmann::json::array();
};

/// "key" for the main tree's entries, "instance/key" for a SubTree instance's.
std::string QualifiedKey(const Entry& entry);

}  // namespace talon::bt
