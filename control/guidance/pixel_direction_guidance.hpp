#pragma once

#include <Eigen/Core>
#include <optional>

#include "control/common/uav_state.hpp"
#include "control/common/velocity_command.hpp"
#include "control/frames/rotation.hpp"
#include "control/guidance/yaw_controller.hpp"

namespace talon::control {

/// The reference design's pixel-direction law: fly at speed V along the ray through the
/// balloon's pixel, o_C = (px, py, f) / sqrt(px^2 + py^2 + f^2) with (px, py) measured from
/// the principal point, so v_WB = R_WB * R_BC * (V * o_C) (the design's V_f = R1 R2 V_c), and
/// turn toward the ray's heading with a saturated yaw-rate command.
///
/// Beyond the reference design, three terms, each off when its input is missing:
/// - terminal speed schedule: V falls linearly from cruise to terminal speed as the range
///   to the balloon falls from slow_down_range_m to terminal_range_m, so the tracker keeps
///   the balloon in frame during the last metres;
/// - spike offset: with a range, the law aims the spike tip, not the camera, at the balloon
///   (the ray becomes p_ST = p_BC + R_BC * (range * o_C) - p_BS, in body);
/// - lead: the pixel is advanced by its image-plane velocity over the time to go (capped), so
///   a swaying balloon is met where it will be. The tracker's pixel velocity includes the flow
///   the vehicle's own rotation causes; that part is removed first, using the state's w_WB_B
///   (with x = px/f, y = py/f and w_C the camera's angular velocity in C, a still point moves
///   at f * (x y w_x - (1 + x^2) w_y + y w_z,  (1 + y^2) w_x - x y w_y - x w_z)), so that
///   turning toward a still balloon does not make the law lead it. The gimbal is taken as
///   still relative to the body.
class PixelDirectionGuidance {
 public:
  struct Params {
    double focal_length_px = 320.0;  ///< 640 px across a 90 degree field of view.
    Eigen::Vector2d principal_point_px = Eigen::Vector2d(320.0, 240.0);
    double cruise_speed_m_s = 2.0;
    double terminal_speed_m_s = 1.0;
    double slow_down_range_m = 6.0;                  ///< Range where slowing starts.
    double terminal_range_m = 2.0;                   ///< Range from which terminal speed holds.
    Eigen::Vector3d p_BC = Eigen::Vector3d::Zero();  ///< Camera centre from body origin, in B.
    Eigen::Vector3d p_BS = Eigen::Vector3d::Zero();  ///< Spike tip from body origin, in B.
    double lead_time_max_s = 1.0;  ///< Cap on the lead horizon; 0 turns the lead off.
    YawController yaw;
  };

  /// One tracked balloon in the current image.
  struct Observation {
    Eigen::Vector2d pixel_px = Eigen::Vector2d::Zero();  ///< Balloon centre, (u right, v down).
    Eigen::Vector2d pixel_velocity_px_s = Eigen::Vector2d::Zero();
    std::optional<double> range_m;  ///< From depth or apparent size, when known.
  };

  struct Output {
    VelocityCommand command;
    FrameVector<Camera> o_C;       ///< Unit ray to the (led) pixel.
    double speed_m_s = 0.0;        ///< V after the terminal schedule.
    double yaw_desired_rad = 0.0;  ///< Heading of the commanded direction.
    double lead_time_s = 0.0;      ///< Horizon the pixel was advanced by.
    Eigen::Vector2d target_pixel_velocity_px_s = Eigen::Vector2d::Zero();  ///< Less own turn.
    bool spike_compensated = false;
  };

  /// Throws std::invalid_argument on non-positive focal length or speeds, a terminal range
  /// above the slow-down range, a negative lead cap or non-finite offsets.
  explicit PixelDirectionGuidance(const Params& params);

  const Params& params() const { return params_; }

  /// The command for one tick. Throws std::invalid_argument on NaN in the observation or
  /// the state, or a negative range.
  Output Compute(const UavState& state, const Rotation<Body, Camera>& R_BC,
                 const Observation& observation) const;

  /// V at a range: cruise beyond slow_down_range_m, terminal inside terminal_range_m, linear
  /// between; cruise when the range is unknown.
  double ScheduledSpeed_m_s(std::optional<double> range_m) const;

  /// The unit ray o_C = (px, py, f) / |(px, py, f)| through a pixel.
  FrameVector<Camera> PixelRay_C(const Eigen::Vector2d& pixel_px) const;

  /// Image-plane velocity of a still point at pixel_px when the camera turns at w_WC_C.
  Eigen::Vector2d RotationalFlow_px_s(const Eigen::Vector2d& pixel_px,
                                      const FrameVector<Camera>& w_WC_C) const;

 private:
  Params params_;
};

}  // namespace talon::control
