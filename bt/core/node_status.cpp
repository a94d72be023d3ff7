#include "bt/core/node_status.hpp"

namespace talon::bt {

std::string_view ToString(NodeStatus status) {
  switch (status) {
    case NodeStatus::kIdle:
      return "IDLE";
    case NodeStatus::kRunning:
      return "RUNNING";
    case NodeStatus::kSuccess:
      return "SUCCESS";
    case NodeStatus::kFailure:
      return "FAILURE";
    case NodeStatus::kSkipped:
      return "SKIPPED";
  }
  return "INVALID";
}

std::optional<NodeStatus> ParseNodeStatus(std::string_view text) {
  if (text == "IDLE") return NodeStatus::kIdle;
  if (text == "RUNNING") return NodeStatus::kRunning;
  if (text == "SUCCESS") return NodeStatus::kSuccess;
  if (text == "FAILURE") return NodeStatus::kFailure;
  if (text == "SKIPPED") return NodeStatus::kSkipped;
  return std::nullopt;
}

}  // namespace talon::bt
