#include "bt/trace/trace_writer.hpp"

#include "bt/core/node_children.hpp"
#include "bt/trace/json_value.hpp"

namespace talon::bt {
namespace {

nlohmann::json ChildUids(const TreeNode& node) {
  nlohmann::json children = nlohmann::json::array();
  for (const TreeNode* child : ChildrenOf(node))
    children.push_back(child->uid());
  return children;
}

nlohmann::json PortsOf(const TreeNode& node) {
  nlohmann::json ports = nlohmann::json::object();
  for (const PortBinding& binding : node.config().ports) {
    if (binding.port == nullptr) continue;
    ports[binding.port->name] = std::string(binding.text);
  }
  return ports;
}

}  // namespace

std::string QualifiedKey(const Entry& entry) {
  const std::string& instance = entry.owner().instance_path();
  return instance.empty() ? entry.key() : instance + "/" + entry.key();
}

nlohmann::json TraceWriter::Header(const Tree& tree, const nlohmann::json& run) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& node : tree.nodes()) {
    nodes.push_back({{"uid", node->uid()},
                     {"name", node->name()},
                     {"path", std::string(node->path())},
                     {"type", node->registration_id()},
                     {"kind", ToString(node->kind())},
                     {"ports", PortsOf(*node)},
                     {"children", ChildUids(*node)}});
  }
  nlohmann::json subtrees = nlohmann::json::array();
  for (const SubtreeInstance& instance : tree.subtrees()) {
    subtrees.push_back({{"instance", instance.instance_path}, {"tree_id", instance.tree_id}});
  }
  return {{"type", "header"},
          {"format", kFormat},
          {"version", kVersion},
          {"talon_version", TALON_VERSION},
          {"tree",
           {{"main_tree_id", tree.main_tree_id()},
            {"file", tree.source_file()},
            {"xml", tree.source_xml()}}},
          {"nodes", std::move(nodes)},
          {"subtrees", std::move(subtrees)},
          {"run", run}};
}

TraceWriter::TraceWriter(std::ostream& out, Tree& tree, nlohmann::json run, nlohmann::json stamp)
    : out_(out), tree_(tree), stamp_(std::move(stamp)) {
  tree_.root_blackboard().SetWriteLog(&write_log_);
  tree_.AddObserver(*this);
  WriteOwn(Header(tree_, run));
}

TraceWriter::~TraceWriter() {
  tree_.RemoveObserver(*this);
  if (tree_.root_blackboard().write_log() == &write_log_) {
    tree_.root_blackboard().SetWriteLog(nullptr);
  }
}

void TraceWriter::WriteRecord(const nlohmann::json& record) {
  out_ << record.dump() << '\n';
}

void TraceWriter::WriteOwn(nlohmann::json record) {
  if (stamp_.is_object()) {
    for (const auto& [key, value] : stamp_.items())
      record[key] = value;
  }
  WriteRecord(record);
}

void TraceWriter::OnStatusChange(const TreeNode& node, NodeStatus previous, NodeStatus next,
                                 double) {
  nlohmann::json change = {node.uid(), ToString(previous), ToString(next)};
  if (next == NodeStatus::kFailure && !node.failure_reason().empty()) {
    change.push_back(node.failure_reason());
  }
  changes_.push_back(std::move(change));
}

void TraceWriter::OnError(const TickError& error, double time_s) {
  WriteOwn({{"type", "error"},
            {"tick", tree_.tick_count()},
            {"t", time_s},
            {"uid", error.uid},
            {"path", error.path},
            {"message", error.message}});
}

void TraceWriter::OnTickEnd(std::int64_t tick, double time_s, NodeStatus root_status) {
  nlohmann::json blackboard = nlohmann::json::object();
  for (const Entry* entry : write_log_.Drain()) {
    blackboard[QualifiedKey(*entry)] = ValueToJson(entry->value());
  }
  WriteOwn({{"type", "tick"},
            {"tick", tick},
            {"t", time_s},
            {"root", ToString(root_status)},
            {"ticked", tree_.ticked_uids()},
            {"changes", std::move(changes_)},
            {"bb", std::move(blackboard)}});
  changes_ = nlohmann::json::array();
}

}  // namespace talon::bt
