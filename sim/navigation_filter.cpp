#include "sim/navigation_filter.hpp"

#include <cmath>
#include <numbers>

#include "sim/check.hpp"

namespace talon::sim {
namespace {

constexpr double kGravity_m_s2 = 9.81;
// Below this the filter would not invert a covariance: a GNSS given as noiseless.
constexpr double kMinMeasurementStd = 1e-3;

Eigen::Quaterniond RotationOf(const Eigen::Vector3d& rotation_vector) {
  const double angle_rad = rotation_vector.norm();
  if (angle_rad < 1e-15) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, rotation_vector / angle_rad));
}

Eigen::Matrix2d MeasurementNoise(double position_std_m, double velocity_std_m_s) {
  const double p = std::max(position_std_m, kMinMeasurementStd);
  const double v = std::max(velocity_std_m_s, kMinMeasurementStd);
  return Eigen::Vector2d(p * p, v * v).asDiagonal();
}

}  // namespace

NavigationFilter::NavigationFilter(const NavigationFilterParams& params,
                                   const GnssParams& gnss_datasheet)
    : params_(params) {
  TALON_SIM_CHECK(params.tilt_gain_per_s >= 0.0 && params.yaw_gain_per_s >= 0.0 &&
                  params.accel_reference_time_constant_s > 0.0 &&
                  params.accel_noise_std_m_s2 > 0.0 && params.vertical_accel_bias_std_m_s2 > 0.0 &&
                  params.vertical_accel_bias_walk_m_s2_sqrt_s >= 0.0);
  measurement_noise_[0] = MeasurementNoise(gnss_datasheet.horizontal_noise_std_m,
                                           gnss_datasheet.velocity_noise_std_m_s);
  measurement_noise_[1] =
      MeasurementNoise(gnss_datasheet.vertical_noise_std_m, gnss_datasheet.velocity_noise_std_m_s);
  ResetCovariance();
}

void NavigationFilter::ResetCovariance() {
  horizontal_covariance_ = measurement_noise_[0];
  vertical_covariance_.setZero();
  vertical_covariance_.topLeftCorner<2, 2>() = measurement_noise_[1];
  vertical_covariance_(2, 2) =
      params_.vertical_accel_bias_std_m_s2 * params_.vertical_accel_bias_std_m_s2;
}

void NavigationFilter::Initialise(const ImuSample& imu, const GnssFix& fix) {
  // Level: the rotation taking the measured "up" (f_B at rest) onto world z, then the
  // compass's heading about world z.
  Eigen::Quaterniond q_level = Eigen::Quaterniond::Identity();
  if (imu.f_B.norm() > 0.5 * kGravity_m_s2) {
    q_level = Eigen::Quaterniond::FromTwoVectors(imu.f_B, Eigen::Vector3d::UnitZ());
  }
  const Eigen::Vector3d x_W = q_level * Eigen::Vector3d::UnitX();
  const double heading_rad = std::atan2(x_W.y(), x_W.x());
  estimate_.q_WB =
      (Eigen::AngleAxisd(imu.yaw_rad - heading_rad, Eigen::Vector3d::UnitZ()) * q_level)
          .normalized();
  estimate_.time_s = imu.time_s;
  estimate_.p_WB = fix.p_WB;
  estimate_.v_WB = fix.v_WB;
  estimate_.w_WB_B = imu.w_WB_B;
  f_low_pass_W_ = estimate_.q_WB * imu.f_B;
  a_reference_W_.setZero();
  gyro_bias_B_.setZero();
  vertical_accel_bias_m_s2_ = 0.0;
  ResetCovariance();
  last_fix_ = fix;
  initialised_ = true;
}

void NavigationFilter::Predict(const ImuSample& imu) {
  TALON_SIM_CHECK(initialised_);
  const double dt_s = imu.time_s - estimate_.time_s;
  TALON_SIM_CHECK(dt_s > 0.0);
  const Eigen::Vector3d w_WB_B = imu.w_WB_B - gyro_bias_B_;
  estimate_.q_WB = (estimate_.q_WB * RotationOf(w_WB_B * dt_s)).normalized();
  CorrectAttitude(imu, dt_s);
  const Eigen::Vector3d a_WB = estimate_.q_WB * imu.f_B -
                               Eigen::Vector3d(0.0, 0.0, kGravity_m_s2 + vertical_accel_bias_m_s2_);
  estimate_.p_WB += estimate_.v_WB * dt_s + 0.5 * dt_s * dt_s * a_WB;
  estimate_.v_WB += a_WB * dt_s;
  estimate_.w_WB_B = w_WB_B;
  estimate_.time_s = imu.time_s;
  PropagateCovariance(dt_s);
  TALON_SIM_CHECK(estimate_.p_WB.allFinite() && estimate_.v_WB.allFinite());
}

void NavigationFilter::CorrectAttitude(const ImuSample& imu, double dt_s) {
  const double blend = 1.0 - std::exp(-dt_s / params_.accel_reference_time_constant_s);
  f_low_pass_W_ += blend * (estimate_.q_WB * imu.f_B - f_low_pass_W_);
  const Eigen::Vector3d reference_W = a_reference_W_ + Eigen::Vector3d(0.0, 0.0, kGravity_m_s2);
  Eigen::Vector3d tilt_error_W = Eigen::Vector3d::Zero();
  // In free fall or a hard impact the specific force says nothing about "up".
  if (f_low_pass_W_.norm() > 0.5 * kGravity_m_s2 && reference_W.norm() > 0.5 * kGravity_m_s2) {
    tilt_error_W = f_low_pass_W_.normalized().cross(reference_W.normalized());
  }
  const double yaw_error_rad =
      std::remainder(imu.yaw_rad - estimate_.Yaw_rad(), 2.0 * std::numbers::pi);
  const double k_tilt = params_.tilt_gain_per_s, k_yaw = params_.yaw_gain_per_s;
  const Eigen::Vector3d correction_W =
      k_tilt * tilt_error_W + k_yaw * yaw_error_rad * Eigen::Vector3d::UnitZ();
  // The integral part learns the gyro bias (Mahony's PI filter), critically damped per
  // axis: k_i = k^2 / 4. Without it a bias would hold the estimated gravity off the measured
  // one, and the Kalman filter would read that as a steady acceleration.
  const Eigen::Vector3d integral_W =
      0.25 *
      (k_tilt * k_tilt * tilt_error_W + k_yaw * k_yaw * yaw_error_rad * Eigen::Vector3d::UnitZ());
  gyro_bias_B_ -= dt_s * (estimate_.q_WB.conjugate() * integral_W);
  estimate_.q_WB = (RotationOf(dt_s * correction_W) * estimate_.q_WB).normalized();
}

void NavigationFilter::PropagateCovariance(double dt_s) {
  // P' = F P F^T + s^2 G G^T with F = [1 dt; 0 1], G = [dt^2/2; dt], written out.
  const double s2 = params_.accel_noise_std_m_s2 * params_.accel_noise_std_m_s2;
  const double dt2 = dt_s * dt_s;
  Eigen::Matrix2d& P = horizontal_covariance_;
  const double p00 = P(0, 0) + 2.0 * dt_s * P(0, 1) + dt2 * P(1, 1) + 0.25 * s2 * dt2 * dt2;
  const double p01 = P(0, 1) + dt_s * P(1, 1) + 0.5 * s2 * dt2 * dt_s;
  P(0, 0) = p00;
  P(0, 1) = P(1, 0) = p01;
  P(1, 1) += s2 * dt2;
  // Vertically the bias enters as a = f - g - b.
  Eigen::Matrix3d F;
  F << 1.0, dt_s, -0.5 * dt2, 0.0, 1.0, -dt_s, 0.0, 0.0, 1.0;
  const Eigen::Vector3d G(0.5 * dt2, dt_s, 0.0);
  const double w2 =
      params_.vertical_accel_bias_walk_m_s2_sqrt_s * params_.vertical_accel_bias_walk_m_s2_sqrt_s;
  vertical_covariance_ = F * vertical_covariance_ * F.transpose() + s2 * G * G.transpose();
  vertical_covariance_(2, 2) += w2 * dt_s;
}

void NavigationFilter::Correct(const GnssFix& fix) {
  TALON_SIM_CHECK(initialised_);
  const double since_last_s = fix.time_s - last_fix_.time_s;
  if (since_last_s > 0.0) {
    const double blend = 1.0 - std::exp(-since_last_s / params_.accel_reference_time_constant_s);
    a_reference_W_ += blend * ((fix.v_WB - last_fix_.v_WB) / since_last_s - a_reference_W_);
  }
  last_fix_ = fix;
  Eigen::Matrix2d& P = horizontal_covariance_;
  const Eigen::Matrix2d K = P * (P + measurement_noise_[0]).inverse();
  for (int axis = 0; axis < 2; ++axis) {
    const Eigen::Vector2d x(estimate_.p_WB(axis), estimate_.v_WB(axis));
    const Eigen::Vector2d z(fix.p_WB(axis), fix.v_WB(axis));
    const Eigen::Vector2d corrected = x + K * (z - x);
    estimate_.p_WB(axis) = corrected(0);
    estimate_.v_WB(axis) = corrected(1);
  }
  P = (Eigen::Matrix2d::Identity() - K) * P;
  P(1, 0) = P(0, 1) = 0.5 * (P(0, 1) + P(1, 0));

  // Vertically H = [I 0]: the fix measures height and climb rate, not the bias.
  Eigen::Matrix3d& V = vertical_covariance_;
  const Eigen::Matrix<double, 3, 2> VHt = V.leftCols<2>();
  const Eigen::Matrix<double, 3, 2> Kz =
      VHt * (V.topLeftCorner<2, 2>() + measurement_noise_[1]).inverse();
  const Eigen::Vector2d innovation(fix.p_WB.z() - estimate_.p_WB.z(),
                                   fix.v_WB.z() - estimate_.v_WB.z());
  const Eigen::Vector3d correction = Kz * innovation;
  estimate_.p_WB.z() += correction(0);
  estimate_.v_WB.z() += correction(1);
  vertical_accel_bias_m_s2_ += correction(2);
  V -= Kz * VHt.transpose();
  V = 0.5 * (V + V.transpose()).eval();
}

}  // namespace talon::sim
