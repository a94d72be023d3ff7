// A scripted nodes::Platform for the mission tests: the test sets the pose and the clock,
// queues camera images (blank, of the camera's size) and depth images, and reads back every
// command the mission sent. Fly() moves the vehicle as a perfect follower of the latest
// command, standing on the ground at z = 0, so closed-loop leaf tests need no simulator.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/core.hpp>
#include <utility>
#include <vector>

#include "control/common/velocity_command.hpp"
#include "nodes/platform/platform.hpp"
#include "perception/camera/camera_intrinsics.hpp"

namespace talon::nodes::test {

/// R_BC of a forward camera: camera z (forward) along body x, camera x (right) along body
/// -y, camera y (down) along body -z.
inline Eigen::Matrix3d ForwardCamera_R_BC() {
  Eigen::Matrix3d R_BC;
  R_BC.col(0) = -Eigen::Vector3d::UnitY();
  R_BC.col(1) = -Eigen::Vector3d::UnitZ();
  R_BC.col(2) = Eigen::Vector3d::UnitX();
  return R_BC;
}

/// 640 x 480 px, 90 degrees across (fx = 320 px), camera and spike at the body origin.
inline PlatformDescription TestDescription() {
  PlatformDescription description;
  description.name = "fake";
  description.forward_camera =
      perception::CameraIntrinsics::FromHorizontalFov(640, 480, 0.5 * 3.14159265358979323846);
  return description;
}

/// The camera's pose for a body pose: X_WC = X_WB * X_BC.
inline Eigen::Isometry3d CameraPose_WC(const PoseEstimate& pose,
                                       const PlatformDescription& description) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = pose.q_WB.normalized().toRotationMatrix();
  X_WB.translation() = pose.p_WB;
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  X_BC.linear() = ForwardCamera_R_BC();
  X_BC.translation() = description.p_BC;
  return X_WB * X_BC;
}

/// A level pose at p_WB facing yaw_rad (counter-clockwise from world x).
inline PoseEstimate LevelPose(const Eigen::Vector3d& p_WB, double yaw_rad, double time_s,
                              const Eigen::Vector3d& v_WB = Eigen::Vector3d::Zero()) {
  PoseEstimate pose;
  pose.time_s = time_s;
  pose.p_WB = p_WB;
  pose.v_WB = v_WB;
  pose.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  return pose;
}

class FakePlatform : public Platform {
 public:
  explicit FakePlatform(PlatformDescription description = TestDescription())
      : description_(std::move(description)) {}

  const PlatformDescription& description() const override { return description_; }
  double time_s() const override { return time_s_; }
  PoseEstimate pose() const override { return LevelPose(p_WB_, yaw_rad_, time_s_, v_WB_); }
  std::vector<CameraImage> TakeCameraImages() override { return std::exchange(images_, {}); }
  std::vector<DepthImage> TakeDepthImages() override { return std::exchange(depth_images_, {}); }
  PlatformHealth health() const override { return health_; }
  void Send(const control::VelocityCommand& command) override { commands_.push_back(command); }

  /// Script: where the vehicle is, which way it faces, how fast it moves.
  void SetPose(const Eigen::Vector3d& p_WB, double yaw_rad = 0.0,
               const Eigen::Vector3d& v_WB = Eigen::Vector3d::Zero()) {
    p_WB_ = p_WB;
    yaw_rad_ = yaw_rad;
    v_WB_ = v_WB;
  }
  void SetTime(double time_s) { time_s_ = time_s; }
  void SetHealth(const PlatformHealth& health) { health_ = health; }

  /// Advances the clock by dt_s, the vehicle following the latest command exactly (at rest
  /// before the first); the ground at z = 0 stops a descent.
  void Fly(double dt_s) {
    const control::VelocityCommand command =
        commands_.empty() ? control::VelocityCommand{} : commands_.back();
    v_WB_ = command.v_WB;
    p_WB_ += v_WB_ * dt_s;
    if (p_WB_.z() <= 0.0 && v_WB_.z() <= 0.0) {
      p_WB_.z() = 0.0;
      v_WB_.z() = 0.0;
    }
    yaw_rad_ += command.yaw_rate_rad_s * dt_s;
    time_s_ += dt_s;
  }

  /// A blank image of the camera's size, taken now from the present pose.
  void QueueImage() {
    QueueImage(cv::Mat::zeros(description_.forward_camera.height_px,
                              description_.forward_camera.width_px, CV_8UC3));
  }
  /// This image (of the camera's size), taken now from the present pose.
  void QueueImage(const cv::Mat& image_bgr) {
    images_.push_back({time_s_, image_bgr, CameraPose_WC(pose(), description_)});
  }
  /// A depth image (registered to the forward camera) exposed at time_s from the present pose.
  void QueueDepthImage(const cv::Mat& depth_m, const perception::CameraIntrinsics& intrinsics,
                       double time_s) {
    depth_images_.push_back({time_s, depth_m, CameraPose_WC(pose(), description_), intrinsics});
  }

  /// Every command sent, oldest first.
  const std::vector<control::VelocityCommand>& commands() const { return commands_; }

 private:
  PlatformDescription description_;
  double time_s_ = 0.0;
  Eigen::Vector3d p_WB_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB_ = Eigen::Vector3d::Zero();
  double yaw_rad_ = 0.0;
  PlatformHealth health_;
  std::vector<CameraImage> images_;
  std::vector<DepthImage> depth_images_;
  std::vector<control::VelocityCommand> commands_;
};

}  // namespace talon::nodes::test
