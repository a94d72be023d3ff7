#include "sim/autopilot.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/check.hpp"

namespace talon::sim {
namespace {

constexpr double kGravity_m_s2 = 9.81;
constexpr double kAirDensity_kgpm3 = 1.225;
constexpr double kMaxYawLead_rad = 0.2;

double WrapAngle_rad(double angle_rad) {
  return std::remainder(angle_rad, 2.0 * std::numbers::pi);
}

Eigen::Vector3d ClampHorizontal(const Eigen::Vector3d& v, double max_horizontal,
                                double max_vertical) {
  Eigen::Vector3d out = v;
  const double horizontal = v.head<2>().norm();
  if (horizontal > max_horizontal) out.head<2>() *= max_horizontal / horizontal;
  out.z() = std::clamp(v.z(), -max_vertical, max_vertical);
  return out;
}

Eigen::Vector3d Vee(const Eigen::Matrix3d& skew) {
  return Eigen::Vector3d(skew(2, 1), skew(0, 2), skew(1, 0));
}

}  // namespace

Autopilot::Autopilot(const MultirotorParams& vehicle, const AutopilotParams& params)
    : vehicle_(vehicle), params_(params), rotor_command_rad_s_(vehicle.rotor_count, 0.0) {
  const double moment_per_thrust_m =
      vehicle.drag_torque_coefficient_Nm_s2_per_rad2 / vehicle.thrust_coefficient_N_s2_per_rad2;
  Eigen::MatrixXd allocation(4, vehicle.rotor_count);
  for (int i = 0; i < vehicle.rotor_count; ++i) {
    const Eigen::Vector3d p_BR = vehicle.RotorPosition_B(i);
    allocation(0, i) = 1.0;
    allocation(1, i) = p_BR.y();
    allocation(2, i) = -p_BR.x();
    allocation(3, i) = -vehicle.RotorSpin(i) * moment_per_thrust_m;
  }
  allocation_pinv_ = allocation.completeOrthogonalDecomposition().pseudoInverse();
  rotor_thrust_N_.setZero(vehicle.rotor_count);
}

void Autopilot::Reset(const EstimatedState& state) {
  v_ref_W_ = state.v_WB;
  a_ref_W_.setZero();
  integral_W_.setZero();
  yaw_ref_rad_ = state.Yaw_rad();
}

const std::vector<double>& Autopilot::Update(const EstimatedState& state,
                                             const VelocityCommand& command, double dt_s) {
  TALON_SIM_CHECK(dt_s > 0.0);
  TALON_SIM_CHECK(command.v.allFinite() && std::isfinite(command.yaw_rate_rad_s));
  SlewReference(CommandedVelocity_W(state, command), dt_s);
  const double yaw_rate_rad_s =
      std::clamp(command.yaw_rate_rad_s, -params_.max_yaw_rate_rad_s, params_.max_yaw_rate_rad_s);
  yaw_ref_rad_ = WrapAngle_rad(yaw_ref_rad_ + yaw_rate_rad_s * dt_s);
  // The reference may lead the vehicle by a bounded angle only: yaw authority is the weakest
  // a multirotor has (and the mixer gives it up first), so an unbounded reference would wind
  // up ahead of the vehicle and the outer loop's yaw-rate commands would make it overshoot.
  const double lead_rad = WrapAngle_rad(yaw_ref_rad_ - state.Yaw_rad());
  yaw_ref_rad_ =
      WrapAngle_rad(state.Yaw_rad() + std::clamp(lead_rad, -kMaxYawLead_rad, kMaxYawLead_rad));

  const Eigen::Vector3d a_W = DesiredAcceleration_W(state, dt_s);
  // Feed forward the drag the vehicle will meet at the reference speed in still air, so the
  // integrator only has to learn the wind.
  const Eigen::Vector3d drag_W =
      -0.5 * kAirDensity_kgpm3 * vehicle_.drag_coefficient * vehicle_.drag_area_m2.x() *
          v_ref_W_.norm() * v_ref_W_ -
      vehicle_.rotor_drag_Ns_per_m * Eigen::Vector3d(v_ref_W_.x(), v_ref_W_.y(), 0.0);
  const Eigen::Vector3d f_W =
      LimitTilt(vehicle_.mass_kg * (a_W + Eigen::Vector3d(0, 0, kGravity_m_s2)) - drag_W);

  const Eigen::Matrix3d R_WB = state.q_WB.toRotationMatrix();
  // Collective thrust is the part of f_W along the present body z.
  const double thrust_N = std::max(0.0, f_W.dot(R_WB.col(2)));
  const Eigen::Vector3d w_des_B = DesiredBodyRates_B(state, f_W, yaw_rate_rad_s);
  const Eigen::Vector3d& I = vehicle_.inertia_kgm2;
  const Eigen::Vector3d Iw = I.cwiseProduct(state.w_WB_B);
  const Eigen::Vector3d tau_B =
      I.cwiseProduct(params_.rate_gain_per_s * (w_des_B - state.w_WB_B)) + state.w_WB_B.cross(Iw);
  Mix(thrust_N, tau_B);
  return rotor_command_rad_s_;
}

Eigen::Vector3d Autopilot::CommandedVelocity_W(const EstimatedState& state,
                                               const VelocityCommand& command) const {
  Eigen::Vector3d v_W = command.v;
  if (command.frame == CommandFrame::kBody) {
    v_W = Eigen::AngleAxisd(state.Yaw_rad(), Eigen::Vector3d::UnitZ()) * command.v;
  }
  return ClampHorizontal(v_W, params_.max_horizontal_speed_m_s, params_.max_vertical_speed_m_s);
}

void Autopilot::SlewReference(const Eigen::Vector3d& v_target_W, double dt_s) {
  const Eigen::Vector3d change =
      ClampHorizontal(v_target_W - v_ref_W_, params_.max_horizontal_accel_m_s2 * dt_s,
                      params_.max_vertical_accel_m_s2 * dt_s);
  a_ref_W_ = change / dt_s;
  v_ref_W_ += change;
}

Eigen::Vector3d Autopilot::DesiredAcceleration_W(const EstimatedState& state, double dt_s) {
  const Eigen::Vector3d error_W = v_ref_W_ - state.v_WB;
  const Eigen::Vector3d unclamped = a_ref_W_ + params_.velocity_gain_per_s * error_W +
                                    params_.velocity_integral_gain_per_s2 * integral_W_;
  const Eigen::Vector3d a_W = ClampHorizontal(unclamped, params_.max_horizontal_accel_m_s2,
                                              params_.max_vertical_accel_m_s2);
  // Anti-windup: integrate only while the output is not saturated.
  if ((a_W - unclamped).norm() < 1e-9) integral_W_ += error_W * dt_s;
  return a_W;
}

Eigen::Vector3d Autopilot::LimitTilt(Eigen::Vector3d f_W) const {
  // Keep some lift whatever the command, then cap the horizontal part at tan(max_tilt).
  f_W.z() = std::max(f_W.z(), 0.2 * vehicle_.mass_kg * kGravity_m_s2);
  const double max_horizontal_N = f_W.z() * std::tan(params_.max_tilt_rad);
  const double horizontal_N = f_W.head<2>().norm();
  if (horizontal_N > max_horizontal_N) f_W.head<2>() *= max_horizontal_N / horizontal_N;
  return f_W;
}

Eigen::Vector3d Autopilot::DesiredBodyRates_B(const EstimatedState& state,
                                              const Eigen::Vector3d& f_W,
                                              double yaw_rate_rad_s) const {
  // Desired attitude R_WD: z along the thrust, x as close to the yaw reference as it allows.
  const Eigen::Vector3d z_D = f_W.normalized();
  const Eigen::Vector3d x_heading(std::cos(yaw_ref_rad_), std::sin(yaw_ref_rad_), 0.0);
  const Eigen::Vector3d y_D = z_D.cross(x_heading).normalized();
  Eigen::Matrix3d R_WD;
  R_WD.col(0) = y_D.cross(z_D);
  R_WD.col(1) = y_D;
  R_WD.col(2) = z_D;
  const Eigen::Matrix3d R_WB = state.q_WB.toRotationMatrix();
  const Eigen::Vector3d error_B = 0.5 * Vee(R_WD.transpose() * R_WB - R_WB.transpose() * R_WD);
  Eigen::Vector3d w_B = -params_.attitude_gain_per_s * error_B;
  // The yaw error has its own, slower gain, plus the commanded rate as feed-forward.
  w_B.z() = -params_.yaw_gain_per_s * error_B.z() + yaw_rate_rad_s * R_WB(2, 2);
  const double tilt_rate = w_B.head<2>().norm();
  if (tilt_rate > params_.max_tilt_rate_rad_s) {
    w_B.head<2>() *= params_.max_tilt_rate_rad_s / tilt_rate;
  }
  return w_B;
}

void Autopilot::Mix(double thrust_N, const Eigen::Vector3d& tau_B) {
  // Yaw comes last, as in PX4's mixer: a multirotor's yaw authority is drag torque, small
  // beside its thrust, so a full yaw demand would drive rotors to their limits and cost the
  // thrust and tilt that keep it in the air. Yaw is scaled down until every rotor fits.
  const Eigen::Vector4d lift_and_tilt(thrust_N, tau_B.x(), tau_B.y(), 0.0);
  rotor_thrust_N_.noalias() = allocation_pinv_ * lift_and_tilt;
  const Eigen::VectorXd yaw_thrust_N = allocation_pinv_.col(3) * tau_B.z();
  const double max_thrust_N = vehicle_.MaxTotalThrust_N() / vehicle_.rotor_count;
  double yaw_share = 1.0;
  for (int i = 0; i < vehicle_.rotor_count; ++i) {
    const double base_N = rotor_thrust_N_(i);
    const double yaw_N = yaw_thrust_N(i);
    if (yaw_N > 0.0 && base_N + yaw_N > max_thrust_N) {
      yaw_share = std::min(yaw_share, std::max(0.0, (max_thrust_N - base_N) / yaw_N));
    } else if (yaw_N < 0.0 && base_N + yaw_N < 0.0) {
      yaw_share = std::min(yaw_share, std::max(0.0, -base_N / yaw_N));
    }
  }
  rotor_thrust_N_ += yaw_share * yaw_thrust_N;
  for (int i = 0; i < vehicle_.rotor_count; ++i) {
    const double t_N = std::clamp(rotor_thrust_N_(i), 0.0, max_thrust_N);
    rotor_command_rad_s_[i] = std::sqrt(t_N / vehicle_.thrust_coefficient_N_s2_per_rad2);
  }
}

double Autopilot::StatedSettlingTime_s(const AutopilotParams& params, double step_m_s,
                                       bool horizontal) {
  const double accel_m_s2 =
      horizontal ? params.max_horizontal_accel_m_s2 : params.max_vertical_accel_m_s2;
  return std::abs(step_m_s) / accel_m_s2 + std::log(20.0) / params.velocity_gain_per_s +
         2.0 / params.attitude_gain_per_s;
}

}  // namespace talon::sim
