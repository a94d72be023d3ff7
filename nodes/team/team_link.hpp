#pragma once

#include <vector>

#include "control/team/team_messages.hpp"

namespace talon::nodes {

/// The one way a UAV's mission talks to its team, as Platform is the one way it talks to its
/// vehicle: reports out (to the task manager and the other UAVs), the manager's state and the
/// others' reports in. The simulator's bus implements it (tools/mission), a radio would too.
class TeamLink {
 public:
  virtual ~TeamLink() = default;
  virtual void Send(const control::UavReport& report) = 0;
  /// Every message arrived since the last call, oldest first.
  virtual std::vector<control::TeamMessage> Receive() = 0;
};

}  // namespace talon::nodes
