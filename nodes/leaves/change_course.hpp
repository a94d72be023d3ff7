#pragma once

#include <Eigen/Core>
#include <optional>

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"
#include "nodes/mission/mission_context.hpp"

namespace talon::nodes {

/// Turns off the search toward the target's estimated position: flies to a point range_m *
/// standoff_fraction from it, at its height, facing it; the point lies downwind of the balloon when
/// the vehicle's tilt has told the wind (from_downwind; TiltWindEstimate), across the wind when
/// downwind is by the nets, else on the line to it. SUCCESS once
/// the target is in view within range_m from that side (at once if it already is); FAILURE
/// when the target is believed popped, or not so by timeout_s.
class ChangeCourse : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Fly toward the target until it is in view within range_m.";
  static bt::PortList Ports();
  ChangeCourse(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}
  /// How far from the preferred side an approach may start, and how far toward the vehicle
  /// the aim point turns from it, at the wind's estimated speed. The body stands 1.75 m
  /// behind the spike's tip: out of the line upwind of the balloon that its freed pole sweeps
  /// it is clear. In a moderate wind the cone is wide and the aim turns (reaching it counts);
  /// in a strong one the balloon, blown about, drags the approach round, so it starts close
  /// to the preferred side, aimed straight at it (ApproachWhileInFrame's upwind guard catches
  /// the rest).
  struct ApproachCone {
    double on_side_rad;
    double aim_turn_rad;
  };
  ApproachCone Cone(const MissionContext& mission) const;
  /// The side of the balloon to come from, given the wind (within the cone's on_side of
  /// it), and the direction from the balloon to aim for: the side turned toward the vehicle
  /// by the cone's aim_turn, so that no detour is flown to reach its middle.
  struct ApproachSide {
    Eigen::Vector2d preferred_W;
    Eigen::Vector2d aim_W;
  };
  /// nullopt: straight from here.
  std::optional<ApproachSide> PreferredSide(const MissionContext& mission,
                                            const Eigen::Vector3d& p_WT, double range_m,
                                            const ApproachCone& cone) const;

  bt::Input<int> target_;
  bt::Input<double> range_m_;
  bt::Input<double> speed_m_s_;
  bt::Input<double> timeout_s_;
  bt::Input<bool> from_downwind_;
  bt::Input<double> untold_wind_m_s_;
  bt::Input<double> standoff_fraction_;
  bt::Input<double> stand_tolerance_m_;
  bt::Input<double> fence_margin_m_;
  bt::Input<bool> alone_in_own_cell_;
  bt::Input<double> side_step_deg_;
  bt::Input<double> side_waived_after_;
  bt::Input<double> ghost_after_s_;
  bt::Input<int> ghost_penalty_attempts_;
  bt::Input<double> moderate_wind_m_s_;
  bt::Input<double> strong_wind_m_s_;
  bt::Input<double> moderate_side_deg_;
  bt::Input<double> moderate_aim_turn_deg_;
  bt::Input<double> strong_side_deg_;
  bt::Input<double> strong_aim_turn_deg_;
  double give_up_s_ = 0.0;
};

}  // namespace talon::nodes
