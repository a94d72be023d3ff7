#pragma once

#include "control/safety/pole_clearance.hpp"
#include "control/team/separation_filter.hpp"
#include "control/team/task_manager.hpp"
#include "nodes/team/team_member.hpp"
#include "nodes/world_model/world_model.hpp"
#include "perception/pipeline/balloon_pipeline.hpp"

namespace talon::nodes {

/// Tunables of the mission loop that no tree needs to see.
struct MissionParams {
  /// The tree ticks at this period of mission time.
  double tick_period_s = 0.05;
  perception::BalloonPipelineParams perception;
  WorldModel::Params world_model;
  double fence_decel_m_s2 = 1.0;
  /// The autopilot's velocity loop takes about half a second to follow a new command; the
  /// fence must brake that much earlier than an instant vehicle would.
  double fence_reaction_s = 0.6;
  /// The fence is enforced this much further inside on the vehicle's own position estimate
  /// than the fence it is scored against: the navigation filter's error (the default
  /// scenario's GNSS bias is 0.3 m, 1 sigma) would otherwise carry a vehicle held on the
  /// fence's line across it.
  double fence_estimate_margin_m = 0.3;
  /// Each colour image is paired with the depth image nearest in exposure time, if no further
  /// than this: the depth camera's period (15 Hz) plus its latency, so that the freshest depth
  /// image pairs even when the simultaneous one is still in flight; the two images' estimated
  /// poses take out the vehicle's motion between them.
  double depth_pairing_s = 0.1;
  /// A view older than this is no view: with nothing newer from the camera, everything
  /// believed in view lapses, so that a leaf flying on a sighting (the approach) notices the
  /// camera has stopped instead of flying on the last pixel. A 30 Hz frame delivered 40 ms late
  /// is at most 73 ms old, 107 ms after a lost one.
  double max_view_age_s = 0.25;
  /// Images more than this apart restart the tracker's motion model rather than predict
  /// across the gap (a camera dropout).
  double max_image_gap_s = 0.5;
  /// Depth images kept for pairing: a few periods of a 15 Hz camera.
  int kept_depth_images = 4;
  /// How far upwind of where its balloon was seen a pole may stand (a 3 m pole leaning 45
  /// degrees in a gust), and the spacing of the points that stand for that line.
  double max_pole_lean_m = 2.25;
  double pole_lean_step_m = 0.75;
  /// Two UAVs' estimates of one balloon differ by up to 5 m (seen from 10 m or more): a
  /// teammate's sighting that close to a belief here is that balloon, not another pole.
  double same_balloon_across_uavs_m = 5.0;
  /// While approaching, a belief not popped this close to the target (horizontally) is taken
  /// for the target itself, seen once with a range error: its pole is not kept from (a phantom
  /// pole under the vehicle would stop its descent to a low balloon).
  double same_balloon_as_target_m = 3.0;
  /// A belief refuted (the depth camera sees further there) after the vehicle came this close
  /// to it (horizontally) may be a balloon popped unseen, the background now seen through
  /// where it stood: its pole is kept from, bare upwind, as a popped one's. The spike's tip is
  /// 1.75 m ahead of the body; a pop by accident (while aligning on it) happens closer.
  double popped_unseen_reach_m = 3.0;
  /// A pole freed of its balloon springs upright to its full length, which the balloon's
  /// height when seen does not tell (wind and the spike lean it, a 3.8 m pole's balloon seen
  /// at 1.9 m): a bare pole may be kept from up to this height above the ground, the rules'
  /// highest balloon (MBZIRC 2020: below 5 m). Off (0: the seen height) by default: at 5 the
  /// detours round popped poles moved later approaches, and as many runs crashed elsewhere
  /// (white 1-50: one crash either way; known_failures seed 12092) as were saved.
  double bare_pole_height_m = 0.0;
  /// The navigation estimate's position error walks (a GNSS bias: 0.02 m/sqrt(s) is 0.55 m
  /// over 750 s), while a pole stays where the estimate put it when its balloon was last
  /// seen: a pole last seen t ago gets this times sqrt(t) more clearance. Off (0) by default:
  /// at 0.02 the wider berths turned the approach of the close_together scenario's seed 5
  /// into a crash, and the crash it was made for (default seed 11141) no longer happens.
  double position_drift_m_sqrt_s = 0.0;
  /// Clearance from the poles of the balloons the UAV believes in, the target's excepted.
  control::PoleClearance::Params poles = {.clearance_m = 2.0};
  /// In a team: distance kept from the other UAVs, and how they report.
  control::SeparationFilter::Params separation;
  TeamMember::Params team;
  /// In a team: the task manager's rules (it runs beside the UAVs, read from the same file).
  control::TaskManager::Params task_manager;

  /// Throws std::invalid_argument naming the first field out of its range (the loop's own
  /// fields; perception, the world model and the filters check theirs when built).
  void Validate() const;
};

}  // namespace talon::nodes
