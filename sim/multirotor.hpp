#pragma once

#include <ode/ode.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "sim/multirotor_params.hpp"
#include "sim/multirotor_state.hpp"

namespace talon::sim {

/// One multirotor as an ODE rigid body: rotors with first-order motor lag, each giving
/// thrust kF * omega^2 along body z and reaction torque kM * omega^2 about it, plus body
/// drag from the airspeed. Owns its collision box and spike geoms (not in any space: the
/// world tests them pairwise with dCollide). The body itself belongs to the ODE world.
class Multirotor {
 public:
  /// Places the vehicle at p_WB with heading yaw_rad, level and at rest; if `hovering`,
  /// its rotors already spin at hover speed (a start in the air), otherwise they are still.
  Multirotor(dWorldID world, const MultirotorParams& params, const Eigen::Vector3d& p_WB,
             double yaw_rad, bool hovering);
  ~Multirotor();
  Multirotor(const Multirotor&) = delete;
  Multirotor& operator=(const Multirotor&) = delete;

  const MultirotorParams& params() const { return params_; }
  const MultirotorState& state() const { return state_; }

  /// Stage "motors": the rotor speeds the autopilot wants (clamped to [0, max]).
  void SetRotorSpeedCommands(const std::vector<double>& omega_rad_s);
  /// Stops the motors for good (a failure or a crash); the vehicle then falls.
  void CutMotors();
  void MarkCrashed();

  /// Stage "forces": advances the motor lag by dt_s and adds rotor and drag forces to the
  /// body for the coming dWorldStep. v_wind_W is the air's velocity at the vehicle.
  void ApplyForces(const Eigen::Vector3d& v_wind_W, double air_density_kgpm3, double dt_s);
  /// Stage "read": copies the integrated pose and velocities into state().
  void ReadState();

  /// Total thrust of the rotors at their actual speeds.
  double TotalThrust_N() const;
  Eigen::Isometry3d X_WB() const;

  dBodyID body() const { return body_; }
  dGeomID collision_box() const { return box_; }
  dGeomID spike() const { return spike_; }
  dGeomID spike_tip() const { return spike_tip_; }
  /// The spike's far end, in the body frame.
  Eigen::Vector3d p_B_spike_tip() const;

 private:
  MultirotorParams params_;
  /// params_.RotorPosition_B(i), computed once.
  std::vector<Eigen::Vector3d> rotor_positions_B_;
  MultirotorState state_;
  dBodyID body_ = nullptr;
  dGeomID box_ = nullptr;
  dGeomID spike_ = nullptr;
  dGeomID spike_tip_ = nullptr;
};

}  // namespace talon::sim
