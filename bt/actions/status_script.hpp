#pragma once

#include <string_view>
#include <vector>

#include "bt/core/node_status.hpp"

namespace talon::bt {

/// The list of statuses a test leaf returns tick after tick ("RUNNING,RUNNING,SUCCESS"; the
/// last repeats). Throws PortValueError for an empty list or an unknown status, naming
/// `port_name` and the column of the bad entry.
class StatusScript {
 public:
  StatusScript() = default;
  StatusScript(std::string_view text, std::string_view port_name, bool allow_running);

  /// The status at the current position; then moves on (staying on the last one).
  NodeStatus Next();
  void Rewind() { position_ = 0; }

 private:
  std::vector<NodeStatus> statuses_;
  std::size_t position_ = 0;
};

}  // namespace talon::bt
