// Shared fixtures of the mission tests: trees built from XML text with the mission's leaves
// registered, run either under a MissionRuntime on a FakePlatform (closed loop) or against a
// MissionContext the test fills by hand (estimates through SetFrame, as the runtime would).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bt/core/node_factory.hpp"
#include "bt/core/tree.hpp"
#include "bt/xml/tree_loader.hpp"
#include "fake_platform.hpp"
#include "nodes/mission/mission_context.hpp"
#include "nodes/mission/mission_runtime.hpp"
#include "nodes/mission/mission_setup.hpp"
#include "nodes/register_mission_nodes.hpp"
#include "perception/camera/pinhole_camera.hpp"
#include "perception/localisation/balloon_estimate.hpp"

namespace talon::nodes::test {

/// `<root BTCPP_format="4"><BehaviorTree ID="Main">body</BehaviorTree></root>`.
inline std::string MainTree(const std::string& body) {
  return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n" + body +
         "\n</BehaviorTree>\n</root>\n";
}

/// A factory with the engine's built-ins and every mission leaf.
inline bt::NodeFactory& WithMissionNodes(bt::NodeFactory& factory) {
  RegisterMissionNodes(factory);
  return factory;
}

/// What a localised balloon at p_WT looks like from a camera at X_WC: its ray, range, pixel
/// box (the 0.45 m balloon's apparent width) and a confirmed track.
inline perception::BalloonEstimate EstimateSeenFrom(const Eigen::Isometry3d& X_WC,
                                                    const perception::PinholeCamera& camera,
                                                    const Eigen::Vector3d& p_WT,
                                                    std::int64_t track_id) {
  perception::BalloonEstimate estimate;
  estimate.track_id = track_id;
  estimate.confirmed = true;
  estimate.p_WT = p_WT;
  estimate.p_CT = X_WC.inverse() * p_WT;
  estimate.range_m = estimate.p_CT.norm();
  estimate.o_CT = estimate.p_CT / estimate.range_m;
  estimate.range_sigma_m = 0.1;
  estimate.bearing_sigma_rad = 0.005;
  estimate.vision_range_m = estimate.range_m;
  const Eigen::Vector2d pixel = camera.ProjectToPixel(estimate.p_CT).value();
  const double width_px = camera.intrinsics().fx_px * 0.45 / estimate.p_CT.z();
  estimate.box_px =
      cv::Rect2d(pixel.x() - 0.5 * width_px, pixel.y() - 0.5 * width_px, width_px, width_px);
  return estimate;
}

/// A tree under a MissionRuntime on a FakePlatform. Members in this order so the factory
/// outlives the tree and the tree outlives the runtime.
class MissionHarness {
 public:
  explicit MissionHarness(const std::string& body, const MissionSetup& setup = {},
                          const MissionParams& params = {},
                          std::optional<TeamMembership> team = std::nullopt)
      : tree_(bt::TreeLoader(WithMissionNodes(factory_)).LoadText(MainTree(body))),
        setup_(setup),
        params_(params),
        team_(team) {}

  FakePlatform& platform() { return platform_; }
  bt::Tree& tree() { return tree_; }
  MissionRuntime& runtime() {
    if (!runtime_) runtime_.emplace(platform_, tree_, setup_, params_, team_);
    return *runtime_;
  }

  /// Updates the runtime and flies the platform in steps of dt_s until the tree finishes or
  /// duration_s has passed; the tree's last status.
  bt::NodeStatus RunFor(double duration_s, double dt_s = 0.05) {
    const double end_s = platform_.time_s() + duration_s;
    bt::NodeStatus status = bt::NodeStatus::kIdle;
    while (platform_.time_s() <= end_s) {
      status = runtime().Update();
      if (runtime().finished()) break;
      platform_.Fly(dt_s);
    }
    return status;
  }

 private:
  bt::NodeFactory factory_;
  FakePlatform platform_;
  bt::Tree tree_;
  MissionSetup setup_;
  MissionParams params_;
  std::optional<TeamMembership> team_;
  std::optional<MissionRuntime> runtime_;
};

/// A tree lent a MissionContext the test drives by hand: the vehicle's pose, the frames'
/// estimates and the tick times. No runtime, so no perception and no safety filters.
class MissionContextTest : public ::testing::Test {
 protected:
  MissionContextTest() {
    RegisterMissionNodes(factory_);
    UseSetup(MissionSetup{});
  }

  /// Rebuilds the context for another setup (before Load).
  void UseSetup(const MissionSetup& setup) {
    context_.emplace(setup, description_, MissionRuntime::FenceFor(setup, MissionParams{}));
    context_->SetVehicle(pose_, PlatformHealth{});
  }

  bt::Tree& Load(const std::string& body, bool provide_context = true) {
    tree_.emplace(bt::TreeLoader(factory_).LoadText(MainTree(body)));
    if (provide_context) tree_->Provide(&*context_);
    return *tree_;
  }

  /// The vehicle's estimate from now on.
  void SetPose(const Eigen::Vector3d& p_WB, double yaw_rad, double time_s,
               const Eigen::Vector3d& v_WB = Eigen::Vector3d::Zero()) {
    pose_ = LevelPose(p_WB, yaw_rad, time_s, v_WB);
    context_->SetVehicle(pose_, PlatformHealth{});
  }

  Eigen::Isometry3d X_WC() const { return CameraPose_WC(pose_, description_); }

  /// A balloon at p_WT as the camera sees it from the present pose.
  perception::BalloonEstimate Seen(const Eigen::Vector3d& p_WT, std::int64_t track_id) const {
    return EstimateSeenFrom(X_WC(), context_->camera(), p_WT, track_id);
  }

  /// One camera frame at the present pose's time holding these balloons.
  void Frame(std::vector<perception::BalloonEstimate> estimates) {
    context_->SetFrame(std::move(estimates), pose_.time_s, X_WC());
  }

  bt::NodeStatus Tick(double now_s) { return tree_->TickOnce(now_s); }

  MissionContext& context() { return *context_; }
  const BelievedBalloon& Belief(int id) {
    const BelievedBalloon* belief = context_->world_model().Find(id);
    if (belief == nullptr) throw std::runtime_error("no belief " + std::to_string(id));
    return *belief;
  }

  PlatformDescription description_ = TestDescription();
  PoseEstimate pose_ = LevelPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  std::optional<MissionContext> context_;
  bt::NodeFactory factory_;
  std::optional<bt::Tree> tree_;
};

}  // namespace talon::nodes::test
