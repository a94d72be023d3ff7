#include "bt/trace/tick_log_writer.hpp"

#include "bt/trace/json_value.hpp"

namespace talon::bt {

TickLogWriter::TickLogWriter(std::ostream& out, const Tree& tree, std::vector<std::string> bb_keys)
    : out_(out), tree_(tree), bb_keys_(std::move(bb_keys)) {}

void TickLogWriter::OnStatusChange(const TreeNode& node, NodeStatus previous, NodeStatus next,
                                   double) {
  changes_.push_back(
      nlohmann::json::array({node.uid(), node.name(), ToString(previous), ToString(next)}));
}

void TickLogWriter::OnError(const TickError& error, double) {
  error_ = error.ToString();
}

void TickLogWriter::OnTickEnd(std::int64_t tick, double, NodeStatus root_status) {
  nlohmann::ordered_json line;
  line["tick"] = tick;
  line["root"] = ToString(root_status);
  line["changes"] = std::move(changes_);
  nlohmann::ordered_json bb = nlohmann::ordered_json::object();
  for (const std::string& key : bb_keys_)
    bb[key] = BlackboardEntryToJson(tree_, key);
  line["bb"] = std::move(bb);
  if (!error_.empty()) line["error"] = error_;
  out_ << line.dump() << '\n';
  changes_ = nlohmann::json::array();
  error_.clear();
}

}  // namespace talon::bt
