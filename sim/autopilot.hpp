#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/autopilot_params.hpp"
#include "sim/estimated_state.hpp"
#include "sim/multirotor_params.hpp"
#include "sim/velocity_command.hpp"

namespace talon::sim {

/// A cascaded multirotor autopilot taking what DJI's SDK takes (velocity in the world or
/// levelled body frame, and a yaw rate) and returning rotor speed commands:
///   1. reference: the command, clamped to the speed limits, is slewed at the acceleration
///      limits into v_ref_W (so a step command becomes a ramp the vehicle can follow);
///   2. velocity loop (PI plus the ramp's acceleration as feed-forward) -> desired
///      acceleration, clamped to the acceleration limits;
///   3. thrust vector f_W = m * (a + g) minus the modelled drag at v_ref, tilted at most
///      max_tilt_rad; with the integrated yaw reference it gives the desired attitude R_WD;
///   4. attitude loop (geometric error on SO(3)) -> desired body rates;
///   5. rate loop -> body torques; a mixer (pseudo-inverse of the rotor allocation) turns
///      collective thrust and torques into rotor speeds.
/// The autopilot flies on what the flight controller knows, never the truth: the navigation
/// filter's velocity and attitude (NavigationFilter) and the gyro's rates, so an estimation
/// error (a tilt from an accelerometer bias, a velocity error) moves the real vehicle.
class Autopilot {
 public:
  Autopilot(const MultirotorParams& vehicle, const AutopilotParams& params);

  /// Forgets the integrator and starts the references from the vehicle's estimated state.
  void Reset(const EstimatedState& state);
  /// One control step of dt_s on the estimate `state`; returns rotor speed commands (one per
  /// rotor).
  const std::vector<double>& Update(const EstimatedState& state, const VelocityCommand& command,
                                    double dt_s);

  /// The velocity reference the loops track now (the slewed command).
  const Eigen::Vector3d& v_ref_W() const { return v_ref_W_; }
  const AutopilotParams& params() const { return params_; }

  /// The stated settling time for a velocity step of step_m_s from hover to within 5 % of
  /// the step (or 0.1 m/s, whichever is larger): the ramp at the acceleration limit, then
  /// the velocity loop's exponential tail, ln(20) / velocity gain, plus one attitude time
  /// constant for the tilt to build up and one to unwind.
  static double StatedSettlingTime_s(const AutopilotParams& params, double step_m_s,
                                     bool horizontal);

 private:
  Eigen::Vector3d CommandedVelocity_W(const EstimatedState& state,
                                      const VelocityCommand& command) const;
  void SlewReference(const Eigen::Vector3d& v_target_W, double dt_s);
  Eigen::Vector3d DesiredAcceleration_W(const EstimatedState& state, double dt_s);
  Eigen::Vector3d LimitTilt(Eigen::Vector3d f_W) const;
  Eigen::Vector3d DesiredBodyRates_B(const EstimatedState& state, const Eigen::Vector3d& f_W,
                                     double yaw_rate_rad_s) const;
  void Mix(double thrust_N, const Eigen::Vector3d& tau_B);

  MultirotorParams vehicle_;
  AutopilotParams params_;
  /// Maps [thrust, tau_x, tau_y, tau_z] to per-rotor thrusts.
  Eigen::MatrixXd allocation_pinv_;
  Eigen::VectorXd rotor_thrust_N_;
  Eigen::Vector3d v_ref_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_ref_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d integral_W_ = Eigen::Vector3d::Zero();
  double yaw_ref_rad_ = 0.0;
  std::vector<double> rotor_command_rad_s_;
};

}  // namespace talon::sim
