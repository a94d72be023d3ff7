#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "sim/estimated_state.hpp"
#include "sim/gnss_params.hpp"
#include "sim/gnss_receiver.hpp"
#include "sim/imu.hpp"
#include "sim/navigation_filter_params.hpp"

namespace talon::sim {

/// The flight controller's navigation filter: what the autopilot flies on and what the
/// mission's pose comes from. It sees the IMU and the GNSS only, never the truth.
///   attitude: q_WB integrates the gyro; a complementary correction turns it, about a world
///     axis at tilt_gain_per_s, so that the low-passed specific force R_WB * f_B lines up
///     with gravity plus the GNSS-measured acceleration (ArduPilot's DCM does the same), and
///     about world z at yaw_gain_per_s toward the compass; an integral of the same errors
///     (gain k^2 / 4: critically damped) learns the gyro bias. The accelerometer bias is not
///     observable: a bias b_a leaves a tilt error b_a / g (phi_x = b_a,y / g,
///     phi_y = -b_a,x / g), the compass bias its own heading error.
///   position, velocity: per world axis a Kalman filter on x = [p, v]; predict every IMU
///     sample with a = R_WB * f_B - g (F = [1 dt; 0 1], Q = s^2 [dt^2/2; dt][dt^2/2; dt]^T,
///     s = params.accel_noise_std_m_s2); correct at each fix with z = [p, v], H = I,
///     R = diag(GNSS position noise^2, velocity noise^2) from the receiver's datasheet.
///     Vertically x = [p, v, b], b the accelerometer's bias along world z: a = f_z - g - b,
///     F = [1 dt -dt^2/2; 0 1 -dt; 0 0 1], Q adds w^2 dt to b (w the bias walk), H = [I 0].
///     The GNSS bias is not observable: the estimate follows it, as a real one does.
class NavigationFilter {
 public:
  NavigationFilter(const NavigationFilterParams& params, const GnssParams& gnss_datasheet);

  /// Starts the filter: levelled on the sample's specific force, heading from its compass,
  /// position and velocity from the fix.
  void Initialise(const ImuSample& imu, const GnssFix& fix);
  /// Propagates to imu.time_s (after the previous sample).
  void Predict(const ImuSample& imu);
  /// Corrects with a fix taken at the time of the last prediction.
  void Correct(const GnssFix& fix);

  bool initialised() const { return initialised_; }
  /// The estimate as of the last sample; w_WB_B is the gyro's reading less the learnt bias
  /// (the rate loop's input).
  const EstimatedState& estimate() const { return estimate_; }
  /// Covariance of [p, v] along world axis 0, 1 or 2 (x and y share one).
  Eigen::Matrix2d covariance(int axis) const {
    return axis < 2 ? horizontal_covariance_
                    : Eigen::Matrix2d(vertical_covariance_.topLeftCorner<2, 2>());
  }
  /// Covariance of the vertical [p, v, b].
  const Eigen::Matrix3d& vertical_covariance() const { return vertical_covariance_; }
  /// The vertical accelerometer bias the filter has learnt, m/s^2 along world z.
  double vertical_accel_bias_m_s2() const { return vertical_accel_bias_m_s2_; }
  /// The gyro bias the attitude filter has learnt.
  const Eigen::Vector3d& gyro_bias_B() const { return gyro_bias_B_; }
  const NavigationFilterParams& params() const { return params_; }

 private:
  void CorrectAttitude(const ImuSample& imu, double dt_s);
  void PropagateCovariance(double dt_s);
  void ResetCovariance();

  NavigationFilterParams params_;
  /// Measurement noise of [p, v]: horizontal and vertical.
  std::array<Eigen::Matrix2d, 2> measurement_noise_;
  Eigen::Matrix2d horizontal_covariance_;
  Eigen::Matrix3d vertical_covariance_;
  double vertical_accel_bias_m_s2_ = 0.0;
  bool initialised_ = false;
  EstimatedState estimate_;
  Eigen::Vector3d f_low_pass_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_reference_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_B_ = Eigen::Vector3d::Zero();
  GnssFix last_fix_;
};

}  // namespace talon::sim
