#include "nodes/mission/mission_runtime.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "nodes/mission/known_poles.hpp"

namespace talon::nodes {

control::Geofence::Params MissionRuntime::FenceFor(const MissionSetup& setup,
                                                   const MissionParams& params) {
  control::Geofence::Params fence;
  fence.area = setup.fence_margin_m > 0.0 ? setup.arena.Inset(setup.fence_margin_m) : setup.arena;
  fence.z_min_m = -1.0;
  fence.z_max_m = setup.arena_height_m - 2.0;
  fence.decel_max_m_s2 = params.fence_decel_m_s2;
  fence.reaction_time_s = params.fence_reaction_s;
  return fence;
}

control::Geofence::Params MissionRuntime::EnforcedFenceFor(const MissionSetup& setup,
                                                           const MissionParams& params) {
  control::Geofence::Params fence = FenceFor(setup, params);
  if (params.fence_estimate_margin_m > 0.0) {
    fence.area = fence.area.Inset(params.fence_estimate_margin_m);
  }
  return fence;
}

MissionRuntime::MissionRuntime(Platform& platform, bt::Tree& tree, const MissionSetup& setup,
                               const MissionParams& params, std::optional<TeamMembership> team)
    : platform_(platform),
      tree_(tree),
      params_((params.Validate(), params)),
      context_(setup, platform.description(), EnforcedFenceFor(setup, params), params.world_model),
      pipeline_(platform.description().forward_camera, params.perception),
      pole_clearance_(params.poles),
      separation_(params.separation) {
  context_.set_tick_period_s(params.tick_period_s);
  if (team) {
    if (team->link == nullptr) throw std::invalid_argument("MissionRuntime: a team needs a link");
    team_.emplace(team->uav_id, *team->link, params.team, std::move(team->plan));
    context_.set_team(&*team_);
  }
  tree_.Provide(&context_);
  next_tick_s_ = platform_.time_s();
}

bt::NodeStatus MissionRuntime::Update() {
  context_.SetVehicle(platform_.pose(), platform_.health());
  ProcessImages();
  if (platform_.time_s() + 1e-9 >= next_tick_s_) {
    Tick();
    next_tick_s_ += params_.tick_period_s;
  }
  return status_;
}

void MissionRuntime::ProcessImages() {
  for (DepthImage& depth : platform_.TakeDepthImages()) {
    depth_images_.push_back(std::move(depth));
    if (depth_images_.size() > static_cast<std::size_t>(params_.kept_depth_images))
      depth_images_.pop_front();
  }
  for (const CameraImage& image : platform_.TakeCameraImages()) {
    double dt_s = last_image_s_ < 0.0 ? 0.0 : image.time_s - last_image_s_;
    if (dt_s > params_.max_image_gap_s) dt_s = 0.0;
    last_image_s_ = image.time_s;
    std::optional<perception::RegisteredDepth> registered;
    if (const DepthImage* depth = NearestDepth(image.time_s)) {
      registered = perception::RegisteredDepth{depth->depth_m, depth->intrinsics, depth->X_WC};
    }
    std::vector<perception::BalloonEstimate> estimates =
        pipeline_.Process(image.image_bgr, dt_s, image.X_WC, registered ? &*registered : nullptr);
    for (const perception::BalloonEstimate& estimate : estimates) {
      if (estimate.depth_fused) ++counters_.depth_fused;
    }
    context_.SetFrame(std::move(estimates), image.time_s, image.X_WC);
    if (registered) context_.SetTargetSpotDepth(TargetSpotDepth(*registered, image.X_WC));
    ++counters_.frames;
  }
  if (last_image_s_ >= 0.0 && platform_.time_s() - last_image_s_ > params_.max_view_age_s) {
    context_.LoseSight();
  }
}

std::optional<MissionContext::SpotDepth> MissionRuntime::TargetSpotDepth(
    const perception::RegisteredDepth& depth, const Eigen::Isometry3d& X_WC) const {
  const std::optional<int> target = context_.current_target();
  const BelievedBalloon* belief = target ? context_.world_model().Find(*target) : nullptr;
  if (belief == nullptr) return std::nullopt;
  // The spot as the localiser would see a balloon there: its ray and its size-based range.
  perception::BalloonEstimate spot;
  const Eigen::Vector3d p_CT = X_WC.inverse() * belief->p_W;
  spot.vision_range_m = p_CT.norm();
  if (!(p_CT.z() > 0.0)) return std::nullopt;
  spot.o_CT = p_CT / spot.vision_range_m;
  const std::optional<perception::DepthReading> reading =
      pipeline_.localiser().SampleDepth(depth, X_WC, spot);
  if (!reading) return std::nullopt;
  const double radius_m = 0.5 * params_.perception.localiser.diameter_m;
  const double surface_range_m = std::isfinite(reading->depth_m)
                                     ? reading->depth_m / spot.o_CT.z() + radius_m
                                     : std::numeric_limits<double>::infinity();
  return MissionContext::SpotDepth{*target, spot.vision_range_m, surface_range_m};
}

const DepthImage* MissionRuntime::NearestDepth(double time_s) const {
  const DepthImage* best = nullptr;
  for (const DepthImage& depth : depth_images_) {
    const double gap_s = std::abs(depth.time_s - time_s);
    if (gap_s <= params_.depth_pairing_s &&
        (best == nullptr || gap_s < std::abs(best->time_s - time_s))) {
      best = &depth;
    }
  }
  return best;
}

void MissionRuntime::Tick() {
  // The team's messages matter only to the tick (the tree, separation, the report): taken in
  // here, at the tree's rate, not at every platform update.
  if (team_) TakeInTeam();
  control::VelocityCommand command;
  if (!finished_) {
    // The approach and search leaves set these on each tick they fly.
    context_.SetApproaching(false);
    context_.SetSearching(false);
    status_ = tree_.TickOnce(platform_.time_s());
    ++counters_.ticks;
    finished_ = status_ == bt::NodeStatus::kSuccess || status_ == bt::NodeStatus::kFailure;
    command = context_.TakeCommand();
  }
  // Apart from the others first, then clear of the poles: a teammate's reported path is kept
  // off by a margin, a pole is hit, so the poles have the last word before the fence (kept
  // off the others first, a UAV was pushed into the leaning pole of the balloon it was
  // turning to).
  if (team_) {
    const control::SeparationFilter::Result apart = separation_.Filter(
        context_.state(), platform_.time_s(), command, team_->Neighbours(platform_.time_s()));
    if (apart.acted) ++counters_.separation_interventions;
    command = apart.command;
  }
  std::vector<control::PoleObstacle> poles = KnownPoles();
  const control::PoleClearance::Result clear =
      pole_clearance_.Filter(context_.state(), command, poles);
  context_.SetKnownPoles(std::move(poles), params_.poles.clearance_m);
  if (clear.acted) ++counters_.pole_interventions;
  command = clear.command;
  const control::Geofence::Result filtered =
      context_.geofence().Filter(context_.state(), command, params_.tick_period_s);
  if (filtered.acted) ++counters_.geofence_interventions;
  last_fence_reason_ = filtered.reason;
  last_command_ = filtered.command;
  platform_.Send(last_command_);
  if (team_) ReportToTeam();
}

void MissionRuntime::TakeInTeam() {
  team_->Receive(platform_.time_s());
  for (const Eigen::Vector3d& p_W : team_->TeamPopped_W()) {
    context_.world_model().MarkPoppedElsewhere(p_W);
  }
}

void MissionRuntime::ReportToTeam() {
  // A claim is for the target the leaves work on; once they have moved on (back to the
  // search, another balloon, home) it lapses even if no ReleaseTarget ran.
  if (const std::optional<int> claimed = team_->claimed_target()) {
    const BelievedBalloon* belief = context_.world_model().Find(*claimed);
    const std::optional<int> target = context_.current_target();
    // Find follows merges, so a target merged into the claimed belief is still the same.
    const bool same_target = target && context_.world_model().Find(*target) == belief;
    if (!same_target || belief == nullptr || belief->popped) {
      team_->Release();
    } else {
      team_->UpdateClaimedPosition(belief->p_W);
    }
  }
  control::UavReport report;
  report.p_W = context_.pose().p_WB;
  report.v_W = context_.pose().v_WB;
  report.healthy = context_.health().flying_ok;
  report.searching = context_.searching();
  report.mission_over = finished_;
  report.popped_W = context_.world_model().PoppedHere_W();
  report.sighted_W = context_.world_model().Standing_W();
  team_->ReportIfDue(platform_.time_s(), std::move(report));
}

std::vector<control::PoleObstacle> MissionRuntime::KnownPoles() const {
  KnownPolesInput input;
  input.world = &context_.world_model();
  input.target = context_.current_target();
  input.approaching = context_.approaching();
  input.downwind_W = context_.downwind_W();
  input.params = &params_;
  input.now_s = platform_.time_s();
  input.ground_z_W = context_.ground_z_W();
  if (team_) {
    input.team_sighted_W = team_->TeamSighted_W();
    input.claim_radius_m = team_->claim_radius_m();
  }
  return nodes::KnownPoles(input);
}

}  // namespace talon::nodes
