#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "control/common/uav_state.hpp"
#include "control/common/velocity_command.hpp"
#include "control/frames/rotation.hpp"
#include "control/safety/geofence.hpp"
#include "control/safety/pole_clearance.hpp"
#include "nodes/mission/mission_setup.hpp"
#include "nodes/mission/tilt_wind_estimate.hpp"
#include "nodes/mission/tip_path.hpp"
#include "nodes/platform/platform.hpp"
#include "nodes/team/team_member.hpp"
#include "nodes/world_model/world_model.hpp"
#include "perception/camera/pinhole_camera.hpp"
#include "perception/localisation/balloon_estimate.hpp"

namespace talon::nodes {

/// An approach a leaf started, for the summary and for scoring against the truth afterwards.
struct ApproachRecord {
  double time_s = 0.0;
  int target_id = 0;
  Eigen::Vector3d p_W_target = Eigen::Vector3d::Zero();
};

/// What the mission's leaves see and do, lent to the tree as a service
/// (bt::TreeContext::Provide) by the MissionRuntime that owns it. Leaves read the vehicle's
/// state, the latest perception and the world model, and ask for a command; the runtime
/// filters and sends it. One per UAV.
class MissionContext {
 public:
  MissionContext(const MissionSetup& setup, const PlatformDescription& description,
                 const control::Geofence::Params& fence,
                 const WorldModel::Params& world_model = {});

  const MissionSetup& setup() const { return setup_; }
  const PlatformDescription& description() const { return description_; }
  const perception::PinholeCamera& camera() const { return camera_; }
  const control::Geofence& geofence() const { return geofence_; }

  double time_s() const { return pose_.time_s; }
  /// Mission time between two ticks of the tree.
  double tick_period_s() const { return tick_period_s_; }
  void set_tick_period_s(double period_s) { tick_period_s_ = period_s; }
  const PoseEstimate& pose() const { return pose_; }
  /// The first pose the mission was given: in a real mission, the vehicle standing in the
  /// take-off zone, so its height is the estimate's reading on the ground then.
  const std::optional<PoseEstimate>& start_pose() const { return start_pose_; }
  /// The ground's height in the estimate's frame: where the first pose, standing in the
  /// take-off zone, put it. Known before the flight it would be home's height, but the GNSS
  /// height's bias (a metre or more) moves the whole estimate; standing at home measures it.
  double ground_z_W() const;
  /// The pose as guidance takes it.
  control::UavState state() const;
  const PlatformHealth& health() const { return health_; }

  /// Which way the wind blows, once the vehicle's tilt in flight has told.
  std::optional<Eigen::Vector2d> downwind_W() const { return wind_.downwind_W(); }
  const TiltWindEstimate& wind() const { return wind_; }

  WorldModel& world_model() { return world_model_; }
  const WorldModel& world_model() const { return world_model_; }
  /// This frame's balloons in view, nearest first, with world positions.
  const std::vector<perception::BalloonEstimate>& estimates() const { return estimates_; }
  /// Frames processed so far: leaves that count frames compare this.
  std::int64_t frame_count() const { return frame_count_; }
  double last_frame_time_s() const { return last_frame_time_s_; }
  /// The camera's attitude relative to the body at the latest frame (a gimbal moves it).
  const control::Rotation<control::Body, control::Camera>& R_BC() const { return R_BC_; }
  const Eigen::Isometry3d& X_WC() const { return X_WC_; }

  /// A leaf asks for this command this tick; the last one asked wins. With none, the
  /// vehicle holds still.
  void Command(const control::VelocityCommand& command);
  /// The target leaves are working on, for the trace.
  void SetCurrentTarget(std::optional<int> target_id) { current_target_ = target_id; }
  std::optional<int> current_target() const { return current_target_; }
  /// While a leaf flies the terminal approach, the target's pole is no obstacle: the spike
  /// has to reach it. Outside the approach every known pole is kept clear of.
  void SetApproaching(bool approaching) { approaching_ = approaching; }
  bool approaching() const { return approaching_; }
  /// An approach (or a fly-through) at target_id begins: recorded for scoring, and the spike
  /// tip's path is followed afresh from here.
  void RecordApproach(int target_id, const Eigen::Vector3d& p_W_target);
  const std::vector<ApproachRecord>& approaches() const { return approaches_; }
  /// How close the spike's tip has come to target_id's estimated centre since the latest
  /// approach began, in 3-D by the vehicle's estimate; +infinity when the latest approach was
  /// at another balloon or none was flown.
  double TipMissSinceApproach_m(int target_id) const;
  /// A search leaf flying its pattern this tick says so: what the UAV passes over is searched
  /// (the team's coverage). Reset before every tick, like approaching.
  void SetSearching(bool searching) { searching_ = searching; }
  bool searching() const { return searching_; }
  /// The search area a search leaf is flying, for the trace.
  void SetSearchArea(const control::ConvexPolygon& area) { search_area_ = area; }
  const std::optional<control::ConvexPolygon>& search_area() const { return search_area_; }

  /// The UAV's side of its team, or nullptr when it flies alone.
  TeamMember* team() const { return team_; }
  void set_team(TeamMember* team) { team_ = team; }

  /// The poles the clearance filter kept the vehicle from at the last tick, and how far: a
  /// leaf choosing where to fly (a viewpoint) keeps out of their way.
  void SetKnownPoles(std::vector<control::PoleObstacle> poles, double clearance_m) {
    known_poles_ = std::move(poles);
    pole_clearance_m_ = clearance_m;
  }
  const std::vector<control::PoleObstacle>& known_poles() const { return known_poles_; }
  /// What the depth camera found at the current target's recorded spot in the latest frame
  /// (MissionRuntime samples a balloon-sized core there, as the localiser does): the range
  /// from the camera of the surface it found, +infinity for none in the depth camera's span.
  /// nullopt without a target, a paired depth image, or the spot in that image.
  struct SpotDepth {
    int target_id = 0;
    double spot_range_m = 0.0;     ///< From the camera to the recorded spot.
    double surface_range_m = 0.0;  ///< To the centre of a balloon whose near side it found.
  };
  const std::optional<SpotDepth>& target_spot_depth() const { return target_spot_depth_; }
  void SetTargetSpotDepth(std::optional<SpotDepth> spot) { target_spot_depth_ = spot; }
  double pole_clearance_m() const { return pole_clearance_m_; }
  /// The nearest balloon in view worth engaging (WorldModel::NearestInView), leaving out
  /// those another UAV of the team has claimed and those further than verify_beyond_m whose
  /// place is not yet verified (BelievedBalloon::verified).
  std::optional<int> EngageableInView(
      int min_consecutive, int max_attempts,
      double verify_beyond_m = std::numeric_limits<double>::infinity()) const;

  /// For MissionRuntime: what came in this cycle, and the command the leaves asked for.
  void SetVehicle(const PoseEstimate& pose, const PlatformHealth& health);
  /// No frame has come for too long: the last frame's estimates and everything in view lapse
  /// (not counted as a frame, so a look that saw nothing is not mistaken for one).
  void LoseSight();
  void SetFrame(std::vector<perception::BalloonEstimate> estimates, double time_s,
                const Eigen::Isometry3d& X_WC);
  /// The command asked for since the last call (hold still when none), and forgets it.
  control::VelocityCommand TakeCommand();

 private:
  /// The spike's tip in the world at `pose` (the vehicle's estimate).
  Eigen::Vector3d TipOf_W(const PoseEstimate& pose) const;

  MissionSetup setup_;
  PlatformDescription description_;
  perception::PinholeCamera camera_;
  control::Geofence geofence_;
  PoseEstimate pose_;
  std::optional<PoseEstimate> start_pose_;
  PlatformHealth health_;
  WorldModel world_model_;
  TiltWindEstimate wind_;
  std::vector<perception::BalloonEstimate> estimates_;
  double tick_period_s_ = 0.05;
  std::int64_t frame_count_ = 0;
  double last_frame_time_s_ = -1.0;
  control::Rotation<control::Body, control::Camera> R_BC_;
  Eigen::Isometry3d X_WC_ = Eigen::Isometry3d::Identity();
  std::optional<control::VelocityCommand> command_;
  std::optional<int> current_target_;
  std::vector<control::PoleObstacle> known_poles_;
  std::optional<SpotDepth> target_spot_depth_;
  double pole_clearance_m_ = 0.0;
  bool approaching_ = false;
  bool searching_ = false;
  TeamMember* team_ = nullptr;
  std::vector<ApproachRecord> approaches_;
  TipPath tip_path_;
  std::optional<control::ConvexPolygon> search_area_;
};

}  // namespace talon::nodes
