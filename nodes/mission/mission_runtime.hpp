#pragma once

#include <deque>
#include <memory>

#include "bt/core/node_status.hpp"
#include "bt/core/tree.hpp"
#include "control/safety/pole_clearance.hpp"
#include "control/team/separation_filter.hpp"
#include "nodes/mission/mission_context.hpp"
#include "nodes/platform/platform.hpp"
#include "nodes/team/team_link.hpp"
#include "nodes/team/team_member.hpp"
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
  /// Clearance from the poles of the balloons the UAV believes in, the target's excepted.
  control::PoleClearance::Params poles = {.clearance_m = 2.0};
  /// In a team: distance kept from the other UAVs, and how they report.
  control::SeparationFilter::Params separation;
  TeamMember::Params team;

  /// Throws std::invalid_argument naming the first field out of its range (the loop's own
  /// fields; perception, the world model and the filters check theirs when built).
  void Validate() const;
};

/// A UAV flying in a team: its number (the task manager's member id) and its radio.
struct TeamMembership {
  int uav_id = 0;
  TeamLink* link = nullptr;
};

/// Counts the loop keeps for the summary.
struct MissionCounters {
  std::int64_t ticks = 0;
  std::int64_t frames = 0;
  std::int64_t geofence_interventions = 0;  ///< Ticks on which the fence changed the command.
  std::int64_t depth_fused = 0;             ///< Balloon estimates whose range took a depth reading.
  std::int64_t pole_interventions = 0;      ///< Ticks on which a pole's clearance changed it.
  std::int64_t separation_interventions = 0;  ///< Ticks on which another UAV's nearness did.
};

/// The loop of one UAV's mission, as DESIGN.md describes it: pull what is new from the
/// Platform, run perception once per image and update the world model, tick the tree at a
/// fixed mission rate, pass the leaves' command through the safety filters (clearance from
/// known poles, separation from the other UAVs of a team, then the geofence, which has the
/// last word) and send it. Leaves therefore never run perception or safety themselves. In a
/// team it also takes in the task manager's messages (balloons popped by others become
/// beliefs popped) and reports the UAV's state at the team's report rate.
class MissionRuntime {
 public:
  /// Lends the tree its MissionContext. Throws std::invalid_argument on bad parameters.
  MissionRuntime(Platform& platform, bt::Tree& tree, const MissionSetup& setup,
                 const MissionParams& params = {},
                 std::optional<TeamMembership> team = std::nullopt);
  MissionRuntime(const MissionRuntime&) = delete;
  MissionRuntime& operator=(const MissionRuntime&) = delete;

  /// Processes what arrived since the last call and ticks the tree when a tick is due.
  /// Returns the tree's status after its latest tick (IDLE before the first). Call it as
  /// often as the platform's clock advances; once the tree has finished it only holds still.
  bt::NodeStatus Update();

  bool finished() const { return finished_; }
  bt::NodeStatus status() const { return status_; }
  const MissionContext& context() const { return context_; }
  const MissionCounters& counters() const { return counters_; }
  const perception::BalloonPipeline& pipeline() const { return pipeline_; }
  /// The command sent on the latest tick, after the geofence.
  const control::VelocityCommand& last_command() const { return last_command_; }
  const std::string& last_fence_reason() const { return last_fence_reason_; }

  /// The fence the runtime enforces for a setup: the arena less fence_margin_m, from just
  /// below the ground (take-off and landing cross any floor) to 2 m under the nets' top.
  static control::Geofence::Params FenceFor(const MissionSetup& setup, const MissionParams& params);

 private:
  void ProcessImages();
  const DepthImage* NearestDepth(double time_s) const;
  void Tick();
  std::vector<control::PoleObstacle> KnownPoles() const;
  void TakeInTeam();
  void ReportToTeam();

  Platform& platform_;
  bt::Tree& tree_;
  MissionParams params_;
  MissionContext context_;
  perception::BalloonPipeline pipeline_;
  control::PoleClearance pole_clearance_;
  control::SeparationFilter separation_;
  std::optional<TeamMember> team_;
  MissionCounters counters_;
  control::VelocityCommand last_command_;
  std::string last_fence_reason_;
  double next_tick_s_ = 0.0;
  double last_image_s_ = -1.0;
  /// The latest depth images, oldest first, for pairing with colour images.
  std::deque<DepthImage> depth_images_;
  bt::NodeStatus status_ = bt::NodeStatus::kIdle;
  bool finished_ = false;
};

}  // namespace talon::nodes
