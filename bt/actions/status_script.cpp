#include "bt/actions/status_script.hpp"

#include "bt/blackboard/text_conversion.hpp"
#include "bt/core/errors.hpp"

namespace talon::bt {

StatusScript::StatusScript(std::string_view text, std::string_view port_name, bool allow_running) {
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view item = detail::Trim(text.substr(start, end - start));
    const std::optional<NodeStatus> status = ParseNodeStatus(item);
    const bool allowed = status && *status != NodeStatus::kIdle &&
                         *status != NodeStatus::kSkipped &&
                         (allow_running || *status != NodeStatus::kRunning);
    if (!allowed) {
      const std::string expected =
          allow_running ? "RUNNING, SUCCESS or FAILURE" : "SUCCESS or FAILURE";
      const std::vector<std::string> names =
          allow_running ? std::vector<std::string>{"RUNNING", "SUCCESS", "FAILURE"}
                        : std::vector<std::string>{"SUCCESS", "FAILURE"};
      throw PortValueError(std::string(port_name),
                           "'" + std::string(item) + "' is not a status (expected " + expected +
                               ")" + DidYouMean(std::string(item), names),
                           static_cast<int>(start) + 1);
    }
    statuses_.push_back(*status);
    start = end + 1;
  }
}

NodeStatus StatusScript::Next() {
  const NodeStatus status = statuses_[position_];
  if (position_ + 1 < statuses_.size()) ++position_;
  return status;
}

}  // namespace talon::bt
