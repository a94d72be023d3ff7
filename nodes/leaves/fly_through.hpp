#pragma once

#include <Eigen/Core>
#include <optional>

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"
#include "nodes/mission/mission_context.hpp"

namespace talon::nodes {

/// The CTU-MRS terminal phase: fly the spike's tip S (where it is with the body level: the
/// pitch of a speed change is not chased) straight through the target's 3-D
/// estimate: at speed_m_s, slowed at brake_m_s2 to a steady through_speed_m_s from
/// steady_before_m short of it, and braked to a stop with the tip overshoot_m past it (the
/// airframe's front still short of the pole; brake_m_s2 0 dashes on at speed_m_s), level
/// at the aim point G's height (held with height_gain_per_s, descending no faster than
/// max_descent_m_s). G is the believed centre raised by aim_above_m; while the camera still
/// refines it the line runs from the tip to it and the yaw turns the body toward it. Inside
/// commit_distance_m the line is frozen (the camera loses the balloon close in) and the tip's
/// distance off it is closed with cross_track_gain_per_s. From pull_up_before_m short of G
/// the vehicle climbs at climb_m_s by climb_height_m, to clear the pole's top.
/// Gates, until the line is frozen (FAILURE with the reason): the target refuted by the depth
/// camera; believed outside the arena or within min_inside_arena_m of its nets; a dash whose
/// end could not stop inside the geofence; a heading (yaw) or course (velocity) further than
/// max_heading_error_deg from the target; the target out of frame for lost_timeout_s; and,
/// where the line is frozen, the tip further than max_below_aim_m below G (the spike would
/// pass under the balloon into its pole). Not
/// started with the target out of view or an estimated wind of max_wind_m_s or more. An
/// attempt on the target is counted once the gates let the attack begin. SUCCESS at the end
/// of the overshoot (Revisit and ConfirmPopped tell whether it burst); FAILURE after
/// timeout_s. Halted, it asks for nothing more; a start begins afresh.
class FlyThrough : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Fly the spike through the target's 3-D estimate at speed, braking to a stop just past it "
      "and short of its pole; abort on a heading error or a target outside the arena.";
  static bt::PortList Ports();
  FlyThrough(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}

  /// Where the spike's tip is aimed: the target's centre, raised by aim_above_m.
  Eigen::Vector3d AimPoint_W(const BelievedBalloon& target) const;
  /// The speed along the line with the tip along_m past the aim point: speed_m_s, slowed to
  /// through_speed_m_s by steady_before_m short of it and braked to the stop at overshoot_m.
  double AlongSpeed_m_s(double along_m) const;
  /// The climb rate that holds the tip S at the aim point G's height.
  double HoldHeight_m_s(const Eigen::Vector3d& p_WS, const Eigen::Vector3d& p_WG) const;
  /// The abort gates, until the line is frozen; the failure reason, or empty. line_W is the
  /// horizontal direction the tip flies toward G.
  std::string GateFailure(const MissionContext& mission, const BelievedBalloon& target,
                          const Eigen::Vector3d& p_WS, const Eigen::Vector3d& p_WG,
                          const Eigen::Vector2d& line_W) const;

  bt::Input<int> target_;
  bt::Input<double> speed_m_s_;
  bt::Input<double> aim_above_m_;
  bt::Input<double> commit_distance_m_;
  bt::Input<double> max_below_aim_m_;
  bt::Input<double> cross_track_gain_per_s_;
  bt::Input<double> height_gain_per_s_;
  bt::Input<double> max_descent_m_s_;
  bt::Input<double> pull_up_before_m_;
  bt::Input<double> climb_m_s_;
  bt::Input<double> climb_height_m_;
  bt::Input<double> overshoot_m_;
  bt::Input<double> through_speed_m_s_;
  bt::Input<double> steady_before_m_;
  bt::Input<double> brake_m_s2_;
  bt::Input<double> max_heading_error_deg_;
  bt::Input<double> course_settle_s_;
  bt::Input<double> min_course_speed_m_s_;
  bt::Input<double> min_inside_arena_m_;
  bt::Input<double> max_wind_m_s_;
  bt::Input<double> lost_timeout_s_;
  bt::Input<double> timeout_s_;

  double start_s_ = 0.0;
  bool attempt_counted_ = false;
  /// The aim point and the horizontal direction the tip flies toward it: the latest, or, once
  /// the line is frozen, those of that moment (frozen_p_WG_ set).
  Eigen::Vector3d aim_p_WG_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d line_W_ = Eigen::Vector2d::UnitX();
  std::optional<Eigen::Vector3d> frozen_p_WG_;
  bool climbing_ = false;
};

}  // namespace talon::nodes
