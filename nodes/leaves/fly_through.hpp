#pragma once

#include <Eigen/Core>
#include <optional>

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"
#include "nodes/mission/mission_context.hpp"

namespace talon::nodes {

/// The CTU-MRS terminal phase: fly the spike's tip straight through the target's 3-D estimate
/// at full speed, with no slow-down, and on past it, level at the aim point's height (held
/// with height_gain_per_s, descending no faster than max_descent_m_s). The line is aimed at
/// the believed centre
/// (raised by aim_above_m) while the camera still refines it; inside commit_distance_m it is
/// frozen, for the camera loses the balloon close in. From pull_up_before_m short of the aim
/// point the vehicle climbs by climb_height_m, so that its airframe passes over the pole's top,
/// and it overshoots by overshoot_m. Abort gates, checked until the line is frozen: the heading
/// (yaw) or the course (velocity) further than max_heading_error_deg from the target's bearing, and
/// a target believed outside the arena or within min_inside_arena_m of its nets. SUCCESS at
/// the end of the overshoot (Revisit and ConfirmPopped tell whether it burst); FAILURE at a
/// gate, at the start in an estimated wind of max_wind_m_s or more, when the target is lost before
/// the line is frozen, or after timeout_s. Each start counts as an attempt on the target.
class FlyThrough : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Fly the spike through the target's 3-D estimate at full speed and on past it, climbing "
      "over its pole; abort on a heading error or a target outside the arena.";
  static bt::PortList Ports();
  FlyThrough(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}

  /// Where the spike's tip is aimed: the target's centre, raised by aim_above_m.
  Eigen::Vector3d AimPoint_W(const BelievedBalloon& target) const;
  /// The climb rate that holds the tip at the aim point's height.
  double HoldHeight_m_s(const Eigen::Vector3d& p_W_tip, const Eigen::Vector3d& p_W_aim) const;
  /// The abort gates, until the line is frozen; the failure reason, or empty.
  std::string GateFailure(const MissionContext& mission, const BelievedBalloon& target,
                          const Eigen::Vector3d& p_W_aim) const;

  bt::Input<int> target_;
  bt::Input<double> speed_m_s_;
  bt::Input<double> aim_above_m_;
  bt::Input<double> commit_distance_m_;
  bt::Input<double> height_gain_per_s_;
  bt::Input<double> max_descent_m_s_;
  bt::Input<double> pull_up_before_m_;
  bt::Input<double> climb_m_s_;
  bt::Input<double> climb_height_m_;
  bt::Input<double> overshoot_m_;
  bt::Input<double> max_heading_error_deg_;
  bt::Input<double> course_settle_s_;
  bt::Input<double> min_course_speed_m_s_;
  bt::Input<double> min_inside_arena_m_;
  bt::Input<double> max_wind_m_s_;
  bt::Input<double> lost_timeout_s_;
  bt::Input<double> timeout_s_;

  double start_s_ = 0.0;
  /// Once frozen: the aim point and the horizontal direction the tip passes it along.
  std::optional<Eigen::Vector3d> frozen_p_W_aim_;
  Eigen::Vector2d frozen_direction_W_ = Eigen::Vector2d::UnitX();
  bool climbing_ = false;
};

}  // namespace talon::nodes
