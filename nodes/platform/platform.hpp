#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "control/common/velocity_command.hpp"
#include "perception/camera/camera_intrinsics.hpp"

namespace talon::nodes {

/// The vehicle's pose and velocity as its own navigation estimates them (never the truth).
struct PoseEstimate {
  double time_s = 0.0;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  /// Angular velocity of the body, expressed in the body frame (the gyro's).
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();
};

/// One image of the forward camera, with when and from where the vehicle believes it was
/// taken.
struct CameraImage {
  double time_s = 0.0;
  cv::Mat image_bgr;
  /// Camera pose in the world from the vehicle's estimate (X_WB_est * X_BC).
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
};

/// One image of the depth camera, registered to the forward camera as RealSense's "align
/// depth to colour" delivers it: the same optical centre and axes, its own resolution and
/// field of view, an ideal pinhole (no distortion). Depth is z along the optical axis in
/// metres, CV_32FC1, 0 where the camera measured nothing.
struct DepthImage {
  /// Exposure time (the image arrives some latency later).
  double time_s = 0.0;
  cv::Mat depth_m;
  /// Camera pose in the world at the exposure, from the vehicle's estimate (X_WB_est * X_BC).
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  perception::CameraIntrinsics intrinsics;
};

/// What the vehicle says about itself.
struct PlatformHealth {
  bool flying_ok = true;  ///< False once motors, power or the autopilot have failed.
  bool camera_ok = true;  ///< False while the camera delivers nothing.
};

/// What does not change during a flight: the forward camera's intrinsics and the spike's
/// tip, so guidance can aim the spike rather than the lens.
struct PlatformDescription {
  std::string name;
  perception::CameraIntrinsics forward_camera;
  Eigen::Vector3d p_BC = Eigen::Vector3d::Zero();  ///< Camera centre from body origin, in B.
  Eigen::Vector3d p_BS = Eigen::Vector3d::Zero();  ///< Spike tip from body origin, in B.
};

/// The one interface through which a mission sees and moves its vehicle: its estimated
/// state, mission time, camera and depth images and health, and velocity plus yaw-rate
/// commands, as DJI's onboard SDK offers them. It gives no ground truth, so a tree that flies
/// the simulator flies a real UAV unchanged. The simulator's implementation is SimPlatform
/// (tools/); a real one wraps the autopilot's SDK.
class Platform {
 public:
  virtual ~Platform() = default;

  virtual const PlatformDescription& description() const = 0;
  /// Mission time: seconds since the mission started.
  virtual double time_s() const = 0;
  virtual PoseEstimate pose() const = 0;
  /// Images since the last call, oldest first.
  virtual std::vector<CameraImage> TakeCameraImages() = 0;
  /// Depth images delivered since the last call, oldest first.
  virtual std::vector<DepthImage> TakeDepthImages() = 0;
  virtual PlatformHealth health() const = 0;
  /// Velocity (world ENU) and yaw rate, held until the next command.
  virtual void Send(const control::VelocityCommand& command) = 0;
};

}  // namespace talon::nodes
