#pragma once

#include <vector>

#include "control/team/task_manager.hpp"
#include "control/team/team_messages.hpp"
#include "nodes/team/team_link.hpp"
#include "sim/message_bus.hpp"
#include "sim/world.hpp"

namespace talon::tools {

/// The team's simulated radio: endpoint 0 is the task manager, endpoint k + 1 is UAV k.
using TeamBus = sim::MessageBus<control::TeamMessage>;

inline int TaskManagerEndpoint() {
  return 0;
}
inline int UavEndpoint(int uav_index) {
  return uav_index + 1;
}

/// nodes::TeamLink on the simulated radio: a UAV's reports go to everyone (the manager and
/// the other UAVs, which use them to keep apart), and it hears everything sent to it.
class SimTeamLink : public nodes::TeamLink {
 public:
  SimTeamLink(TeamBus& bus, const sim::World& world, int uav_index)
      : bus_(bus), world_(world), uav_index_(uav_index) {}
  void Send(const control::UavReport& report) override {
    bus_.Broadcast(UavEndpoint(uav_index_), report, world_.time_s());
  }
  std::vector<control::TeamMessage> Receive() override {
    return bus_.Receive(UavEndpoint(uav_index_), world_.time_s());
  }

 private:
  TeamBus& bus_;
  const sim::World& world_;
  int uav_index_;
};

/// The task manager as a station on the radio, run at its own rate: it takes in the reports
/// that have arrived, looks for silent UAVs, and broadcasts the team's state.
class SimTaskManager {
 public:
  SimTaskManager(TeamBus& bus, control::TaskManager manager, double period_s)
      : bus_(bus), manager_(std::move(manager)), period_s_(period_s) {}

  void Update(double time_s) {
    if (time_s + 1e-9 < next_s_) return;
    next_s_ += period_s_;
    for (control::TeamMessage& message : bus_.Receive(TaskManagerEndpoint(), time_s)) {
      if (const auto* report = std::get_if<control::UavReport>(&message)) {
        manager_.Receive(*report, time_s);
      }
    }
    manager_.Update(time_s);
    bus_.Broadcast(TaskManagerEndpoint(), manager_.State(time_s), time_s);
  }

  const control::TaskManager& manager() const { return manager_; }

 private:
  TeamBus& bus_;
  control::TaskManager manager_;
  double period_s_;
  double next_s_ = 0.0;
};

}  // namespace talon::tools
