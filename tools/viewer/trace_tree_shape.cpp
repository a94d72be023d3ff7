#include "tools/viewer/trace_tree_shape.hpp"

#include <string>
#include <utility>
#include <vector>

namespace talon::viewer {
namespace {

std::string Uid(int uid) {
  return "node " + std::to_string(uid);
}

void IndexNodes(TraceRun& run) {
  run.index_of_uid.clear();
  run.index_of_uid.reserve(run.nodes.size());
  for (std::size_t i = 0; i < run.nodes.size(); ++i) {
    // The engine numbers from 1; -1 is parent_uid's "none".
    if (run.nodes[i].uid < 1) {
      throw TraceFormatError("node uid " + std::to_string(run.nodes[i].uid) +
                             " is not a positive number");
    }
    if (!run.index_of_uid.emplace(run.nodes[i].uid, i).second) {
      throw TraceFormatError("the header lists " + Uid(run.nodes[i].uid) + " twice");
    }
  }
}

void LinkParents(TraceRun& run) {
  for (TraceNode& node : run.nodes)
    node.parent_uid = -1;
  for (const TraceNode& node : run.nodes) {
    for (const int child : node.children) {
      if (child == node.uid) throw TraceFormatError(Uid(node.uid) + " lists itself as a child");
      const auto found = run.index_of_uid.find(child);
      if (found == run.index_of_uid.end()) {
        throw TraceFormatError(Uid(node.uid) + " lists child " + std::to_string(child) +
                               ", which the header does not list");
      }
      TraceNode& listed = run.nodes[found->second];
      if (listed.parent_uid >= 0) {
        throw TraceFormatError(Uid(child) + " is a child of both node " +
                               std::to_string(listed.parent_uid) + " and node " +
                               std::to_string(node.uid));
      }
      listed.parent_uid = node.uid;
    }
  }
}

// With one parent each, a node the root does not reach is on a cycle or hangs from one.
void CheckReachedFromRoot(const TraceRun& run, std::size_t root) {
  std::vector<bool> reached(run.nodes.size(), false);
  std::vector<std::pair<std::size_t, int>> pending = {{root, 1}};  // index, depth
  reached[root] = true;
  while (!pending.empty()) {
    const auto [index, depth] = pending.back();
    pending.pop_back();
    if (depth > kMaxTraceTreeDepth) {
      throw TraceFormatError("the tree nests deeper than " + std::to_string(kMaxTraceTreeDepth) +
                             " levels (at " + Uid(run.nodes[index].uid) + ")");
    }
    for (const int child : run.nodes[index].children) {
      const std::size_t at = run.index_of_uid.at(child);
      reached[at] = true;
      pending.emplace_back(at, depth + 1);
    }
  }
  for (std::size_t i = 0; i < run.nodes.size(); ++i) {
    if (!reached[i]) {
      throw TraceFormatError(Uid(run.nodes[i].uid) + " is on a cycle of nodes (the root " +
                             std::to_string(run.nodes[root].uid) + " does not reach it)");
    }
  }
}

}  // namespace

void LinkTraceTree(TraceRun& run) {
  IndexNodes(run);
  LinkParents(run);
  std::size_t root = run.nodes.size();
  for (std::size_t i = 0; i < run.nodes.size(); ++i) {
    if (run.nodes[i].parent_uid >= 0) continue;
    if (root != run.nodes.size()) {
      throw TraceFormatError("the header has two roots, node " +
                             std::to_string(run.nodes[root].uid) + " and node " +
                             std::to_string(run.nodes[i].uid));
    }
    root = i;
  }
  if (root == run.nodes.size()) {
    throw TraceFormatError("every node is some node's child: the nodes form a cycle");
  }
  CheckReachedFromRoot(run, root);
}

}  // namespace talon::viewer
