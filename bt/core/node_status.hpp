#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>

#include "bt/blackboard/text_conversion.hpp"

namespace talon::bt {

/// The result of ticking a node, and the state a node is in between ticks.
/// IDLE: not started or reset. SKIPPED is returned to a parent but never stored.
enum class NodeStatus : std::uint8_t { kIdle, kRunning, kSuccess, kFailure, kSkipped };

/// "IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED": the names BehaviorTree.CPP prints.
std::string_view ToString(NodeStatus status);

/// Parses the upper-case names above; nullopt for anything else.
std::optional<NodeStatus> ParseNodeStatus(std::string_view text);

inline bool IsCompleted(NodeStatus status) {
  return status == NodeStatus::kSuccess || status == NodeStatus::kFailure;
}

/// RUNNING, SUCCESS or FAILURE: a node that is doing or has done something this run.
inline bool IsActive(NodeStatus status) {
  return status != NodeStatus::kIdle && status != NodeStatus::kSkipped;
}

/// Lets ports take a status as text (Precondition's `else="FAILURE"`).
template <>
struct EnumNames<NodeStatus> {
  static constexpr std::pair<std::string_view, NodeStatus> kValues[] = {
      {"SUCCESS", NodeStatus::kSuccess},
      {"FAILURE", NodeStatus::kFailure},
      {"RUNNING", NodeStatus::kRunning},
      {"SKIPPED", NodeStatus::kSkipped}};
};

}  // namespace talon::bt
