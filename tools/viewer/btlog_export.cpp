#include "tools/viewer/btlog_export.hpp"

#include <cmath>
#include <cstdint>
#include <map>
#include <set>

#include "bt/xml/palette_writer.hpp"
#include "tools/viewer/trace_record.hpp"

namespace talon::viewer {
namespace {

std::string Attribute(const std::string& name, const std::string& value) {
  return " " + name + "=\"" + bt::EscapeXml(value) + "\"";
}

std::string PortAttributes(const TraceNode& node) {
  std::string attributes;
  for (const auto& [port, text] : node.ports.items()) {
    attributes += Attribute(port, text.is_string() ? text.get<std::string>() : text.dump());
  }
  return attributes;
}

// The tree ID a SubTree node instantiates, from the header's list of instances.
std::string SubtreeId(const TraceRun& run, const TraceNode& node) {
  const auto instances = run.header.find("subtrees");
  if (instances == run.header.end() || !instances->is_array()) return node.name;
  for (const nlohmann::json& instance : *instances) {
    if (StringField(instance, "instance") == node.path) return StringField(instance, "tree_id");
  }
  return node.name;
}

struct XmlWriter {
  const TraceRun& run;
  std::string body;
  std::vector<const TraceNode*> subtree_nodes;

  void Node(const TraceNode& node, int depth) {
    const std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
    if (node.type == "SubTree") {
      body += indent + "<SubTree" + Attribute("ID", SubtreeId(run, node)) +
              Attribute("_fullpath", node.path) + Attribute("_uid", std::to_string(node.uid)) +
              PortAttributes(node) + "/>\n";
      subtree_nodes.push_back(&node);
      return;
    }
    body += indent + "<" + node.type + Attribute("name", node.name) +
            Attribute("_uid", std::to_string(node.uid)) + PortAttributes(node);
    if (node.children.empty()) {
      body += "/>\n";
      return;
    }
    body += ">\n";
    for (const int child : node.children) {
      if (const TraceNode* found = run.FindNode(child)) Node(*found, depth + 1);
    }
    body += indent + "</" + node.type + ">\n";
  }

  void Tree(const std::string& id, const std::string& fullpath, const TraceNode& root) {
    body += "  <BehaviorTree" + Attribute("ID", id) + Attribute("_fullpath", fullpath) + ">\n";
    Node(root, 2);
    body += "  </BehaviorTree>\n";
  }
};

std::string Models(const TraceRun& run) {
  // One model per type, with every port any of its nodes was given.
  std::map<std::string, std::pair<std::string, std::set<std::string>>> models;
  for (const TraceNode& node : run.nodes) {
    if (node.type == "SubTree" || node.kind.empty()) continue;
    auto& [kind, ports] = models[node.type];
    kind = node.kind;
    for (const auto& [port, text] : node.ports.items())
      ports.insert(port);
  }
  std::string xml = "  <TreeNodesModel>\n";
  for (const auto& [type, model] : models) {
    xml += "    <" + model.first + Attribute("ID", type);
    if (model.second.empty()) {
      xml += "/>\n";
      continue;
    }
    xml += ">\n";
    for (const std::string& port : model.second) {
      xml += "      <input_port" + Attribute("name", port) + "/>\n";
    }
    xml += "    </" + model.first + ">\n";
  }
  return xml + "  </TreeNodesModel>\n";
}

// BT.CPP's NodeStatus values, which the format stores; spelled out so that reordering our
// enum cannot change the file.
std::uint8_t BtcppStatusCode(bt::NodeStatus status) {
  switch (status) {
    case bt::NodeStatus::kIdle:
      return 0;
    case bt::NodeStatus::kRunning:
      return 1;
    case bt::NodeStatus::kSuccess:
      return 2;
    case bt::NodeStatus::kFailure:
      return 3;
    case bt::NodeStatus::kSkipped:
      return 4;
  }
  return 0;
}

void AppendLittleEndian(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i)
    out += static_cast<char>((value >> (8 * i)) & 0xFF);
}

}  // namespace

std::string BtlogTreeXml(const TraceRun& run) {
  XmlWriter writer{run, "", {}};
  const auto tree = run.header.find("tree");
  const std::string main_id = tree == run.header.end()
                                  ? run.Root().name
                                  : StringField(*tree, "main_tree_id", run.Root().name);
  writer.Tree(main_id, "", run.Root());
  // SubTree instances come after the tree that holds them, each one's root its only child.
  for (std::size_t i = 0; i < writer.subtree_nodes.size(); ++i) {
    const TraceNode& subtree = *writer.subtree_nodes[i];
    if (subtree.children.empty()) continue;
    if (const TraceNode* root = run.FindNode(subtree.children.front())) {
      writer.Tree(SubtreeId(run, subtree), subtree.path, *root);
    }
  }
  return "<root BTCPP_format=\"4\">\n" + writer.body + Models(run) + "</root>\n";
}

std::string ToBtlog(const TraceRun& run) {
  const std::string xml = BtlogTreeXml(run);
  std::string out = "BTCPP4-FileLogger2";
  out += static_cast<char>(1);  // protocol
  AppendLittleEndian(out, static_cast<std::uint32_t>(xml.size()), 4);
  out += xml;
  AppendLittleEndian(out, 0, 8);
  constexpr std::uint64_t kMaxTimestamp_us = (std::uint64_t{1} << 48) - 1;
  for (const TraceTick& tick : run.ticks) {
    const auto time_us = static_cast<std::uint64_t>(std::llround(std::max(0.0, tick.t_s) * 1e6));
    for (const StatusChange& change : tick.changes) {
      AppendLittleEndian(out, std::min(time_us, kMaxTimestamp_us), 6);
      AppendLittleEndian(out, static_cast<std::uint16_t>(change.uid), 2);
      AppendLittleEndian(out, BtcppStatusCode(change.to), 1);
    }
  }
  return out;
}

}  // namespace talon::viewer
