#include "bt/trace/tree_printer.hpp"

#include "bt/core/node_children.hpp"

namespace talon::bt {
std::string_view StatusColour(NodeStatus status) {
  switch (status) {
    case NodeStatus::kSuccess:
      return "\033[32m";
    case NodeStatus::kFailure:
      return "\033[31m";
    case NodeStatus::kRunning:
      return "\033[33m";
    case NodeStatus::kSkipped:
      return "\033[36m";
    case NodeStatus::kIdle:
      break;
  }
  return "\033[2m";
}

namespace {

void PrintNode(const TreeNode& node, int depth, std::string& out,
               const std::function<NodeStatus(const TreeNode&)>& status_of,
               const std::function<bool(const TreeNode&)>& ticked,
               const TreePrintOptions& options) {
  const NodeStatus status = status_of(node);
  out.append(static_cast<std::size_t>(depth) * 4, ' ');
  if (options.colour) out += StatusColour(status);
  out += '[';
  out += StatusMark(status);
  out += "] ";
  out += node.registration_id();
  if (node.name() != node.registration_id()) out += " '" + node.name() + "'";
  if (status == NodeStatus::kFailure && !node.failure_reason().empty()) {
    out += " (" + node.failure_reason() + ")";
  }
  if (options.colour) out += "\033[0m";
  if (options.mark_ticked && ticked(node)) out += "  <";
  out += '\n';
  for (const TreeNode* child : ChildrenOf(node)) {
    PrintNode(*child, depth + 1, out, status_of, ticked, options);
  }
}

}  // namespace

std::string_view StatusMark(NodeStatus status) {
  switch (status) {
    case NodeStatus::kSuccess:
      return "✓";
    case NodeStatus::kFailure:
      return "✕";
    case NodeStatus::kRunning:
      return "*";
    case NodeStatus::kSkipped:
      return "~";
    case NodeStatus::kIdle:
      break;
  }
  return "-";
}

std::string PrintTree(const Tree& tree, const std::function<NodeStatus(const TreeNode&)>& status_of,
                      const std::function<bool(const TreeNode&)>& ticked,
                      const TreePrintOptions& options) {
  std::string out;
  PrintNode(tree.root(), 0, out, status_of, ticked, options);
  return out;
}

}  // namespace talon::bt
