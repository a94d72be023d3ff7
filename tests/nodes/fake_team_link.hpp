#pragma once

#include <utility>
#include <vector>

#include "nodes/team/team_link.hpp"

namespace talon::nodes::test {

/// A TeamLink the test plays the task manager and the other UAVs through: what the UAV sent,
/// and what it will hear on its next Receive.
class FakeTeamLink : public TeamLink {
 public:
  void Send(const control::UavReport& report) override { sent_.push_back(report); }
  std::vector<control::TeamMessage> Receive() override { return std::exchange(inbox_, {}); }

  void Deliver(control::TeamMessage message) { inbox_.push_back(std::move(message)); }
  const std::vector<control::UavReport>& sent() const { return sent_; }

 private:
  std::vector<control::UavReport> sent_;
  std::vector<control::TeamMessage> inbox_;
};

}  // namespace talon::nodes::test
