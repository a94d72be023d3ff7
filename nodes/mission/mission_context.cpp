#include "nodes/mission/mission_context.hpp"

#include <cmath>
#include <limits>

namespace talon::nodes {

MissionContext::MissionContext(const MissionSetup& setup, const PlatformDescription& description,
                               const control::Geofence::Params& fence,
                               const WorldModel::Params& world_model)
    : setup_(setup),
      description_(description),
      camera_(description.forward_camera),
      geofence_(fence),
      world_model_(world_model) {
  setup_.Validate();
}

control::UavState MissionContext::state() const {
  control::UavState state;
  state.p_WB = pose_.p_WB;
  state.v_WB = pose_.v_WB;
  state.R_WB = control::Rotation<control::World, control::Body>(pose_.q_WB);
  state.w_WB_B = pose_.w_WB_B;
  return state;
}

void MissionContext::Command(const control::VelocityCommand& command) {
  command_ = command;
}

void MissionContext::RecordApproach(int target_id, const Eigen::Vector3d& p_W_target) {
  approaches_.push_back({time_s(), target_id, p_W_target});
  tip_path_.Restart();
  tip_path_.Add(TipOf_W(pose_));
}

Eigen::Vector3d MissionContext::TipOf_W(const PoseEstimate& pose) const {
  return pose.p_WB + pose.q_WB.normalized() * description_.p_BS;
}

double MissionContext::TipMissSinceApproach_m(int target_id) const {
  const BelievedBalloon* target = world_model_.Find(target_id);
  if (approaches_.empty() || target == nullptr ||
      world_model_.Find(approaches_.back().target_id) != target) {
    return std::numeric_limits<double>::infinity();
  }
  return tip_path_.DistanceTo_m(target->p_W);
}

void MissionContext::SetVehicle(const PoseEstimate& pose, const PlatformHealth& health) {
  wind_.Update(pose);
  if (!start_pose_) start_pose_ = pose;
  pose_ = pose;
  health_ = health;
  world_model_.NoteVehicleAt(pose.p_WB);
  if (!approaches_.empty()) tip_path_.Add(TipOf_W(pose));
}

double MissionContext::ground_z_W() const {
  const double home_z_W = setup_.p_W_home.z();
  if (!start_pose_) return home_z_W;
  const double ground_z_W = start_pose_->p_WB.z() - setup_.takeoff_height_m;
  return std::abs(ground_z_W - home_z_W) <= setup_.takeoff_height_tolerance_m ? ground_z_W
                                                                              : home_z_W;
}

void MissionContext::LoseSight() {
  estimates_.clear();
  target_spot_depth_.reset();
  world_model_.LoseSight();
}

void MissionContext::SetFrame(std::vector<perception::BalloonEstimate> estimates, double time_s,
                              const Eigen::Isometry3d& X_WC) {
  estimates_ = std::move(estimates);
  target_spot_depth_.reset();
  // Round things of the balloons' colour where the rules stand no balloon are not believed in.
  std::vector<perception::BalloonEstimate> plausible;
  const double ground_z_W = this->ground_z_W();
  for (const perception::BalloonEstimate& estimate : estimates_) {
    if (setup_.MayHoldBalloon(estimate.p_WT, ground_z_W)) plausible.push_back(estimate);
  }
  world_model_.Update(plausible, time_s);
  ++frame_count_;
  last_frame_time_s_ = time_s;
  X_WC_ = X_WC;
  const Eigen::Matrix3d R_WB = pose_.q_WB.normalized().toRotationMatrix();
  R_BC_ = control::Rotation<control::Body, control::Camera>(R_WB.transpose() * X_WC.linear());
}

control::VelocityCommand MissionContext::TakeCommand() {
  control::VelocityCommand command = command_.value_or(control::VelocityCommand{});
  command_.reset();
  return command;
}

std::optional<int> MissionContext::EngageableInView(int min_consecutive, int max_attempts,
                                                    double verify_beyond_m) const {
  return world_model_.NearestInView(min_consecutive, max_attempts,
                                    [this, verify_beyond_m](const BelievedBalloon& belief) {
                                      if (!belief.verified && belief.range_m > verify_beyond_m)
                                        return false;
                                      return team_ == nullptr || !team_->ClaimedByOther(belief.p_W);
                                    });
}

}  // namespace talon::nodes
