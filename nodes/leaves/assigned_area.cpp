#include "nodes/leaves/assigned_area.hpp"

#include "bt/core/errors.hpp"
#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"
#include "nodes/leaves/polygon_text.hpp"

namespace talon::nodes {

bt::PortList AssignedArea::Ports() {
  return {bt::OutputPort<std::string>("area", "the area, as polygon text for SearchArea"),
          bt::OutputPort<int>("area_id", "its id, for AreaSearched"),
          bt::InputPort<double>("timeout_s", "10", "fail if the task manager gives none by then")
              .Positive(),
          bt::InputPort<bool>("alone_sweeps_arena", "false",
                              "with the task manager silent, after its own cell sweep the whole "
                              "search area (a teammate may have failed unseen) rather than its "
                              "own cell again; with no radio nothing keeps the UAVs apart")};
}

AssignedArea::AssignedArea(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      area_(config, "area"),
      area_id_(config, "area_id"),
      timeout_s_(config, "timeout_s"),
      alone_sweeps_arena_(config, "alone_sweeps_arena") {}

bt::NodeStatus AssignedArea::OnStart() {
  give_up_s_ = now_s() + timeout_s_.Get();
  return OnRunning();
}

bt::NodeStatus AssignedArea::OnRunning() {
  const TeamMember* team = MissionOf(*this).team();
  if (team == nullptr) {
    throw bt::RuntimeError(
        "this UAV flies alone: no task manager assigns areas (a team tree needs a scenario with "
        "several UAVs)");
  }
  std::optional<control::Assignment> assignment = team->assignment();
  // Counted failed, the manager gives this UAV nothing until it hears from it again, which on
  // a lossy radio may be long after timeout_s: go on alone meanwhile, as with no manager.
  if (!assignment && (team->ManagerSilent(now_s()) || team->CountedFailed())) {
    assignment = team->AloneAssignment(alone_sweeps_arena_.Get());
  }
  if (assignment) {
    area_.Set(FormatPolygonText(assignment->area));
    area_id_.Set(assignment->id);
    return bt::NodeStatus::kSuccess;
  }
  if (now_s() >= give_up_s_) {
    SetFailureReason(team->heard_manager() ? "the task manager has no area for this UAV"
                                           : "no word from the task manager");
    return bt::NodeStatus::kFailure;
  }
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
