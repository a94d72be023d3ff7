#pragma once

#include <deque>
#include <memory>

#include "bt/core/node_status.hpp"
#include "bt/core/tree.hpp"
#include "control/safety/pole_clearance.hpp"
#include "control/team/separation_filter.hpp"
#include "nodes/mission/mission_context.hpp"
#include "nodes/mission/mission_params.hpp"
#include "nodes/platform/platform.hpp"
#include "nodes/team/team_link.hpp"
#include "nodes/team/team_member.hpp"
#include "perception/pipeline/balloon_pipeline.hpp"

namespace talon::nodes {

/// A UAV flying in a team: its number (the task manager's member id) and its radio.
struct TeamMembership {
  int uav_id = 0;
  TeamLink* link = nullptr;
  /// Its cell of the team's first partition and the search area, for flying on alone.
  TeamMember::Plan plan;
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

  /// The fence a run is scored by: the arena less fence_margin_m, from just below the ground
  /// (take-off and landing cross any floor) to 2 m under the nets' top.
  static control::Geofence::Params FenceFor(const MissionSetup& setup, const MissionParams& params);
  /// The fence the mission flies by, on the vehicle's estimate: FenceFor's, its area inset
  /// by params.fence_estimate_margin_m. Every leaf sees it (GeofenceOK too) and the last
  /// filter holds commands to it; scoring uses FenceFor's.
  static control::Geofence::Params EnforcedFenceFor(const MissionSetup& setup,
                                                    const MissionParams& params);

 private:
  void ProcessImages();
  const DepthImage* NearestDepth(double time_s) const;
  std::optional<MissionContext::SpotDepth> TargetSpotDepth(const perception::RegisteredDepth& depth,
                                                           const Eigen::Isometry3d& X_WC) const;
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
