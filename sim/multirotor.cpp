#include "sim/multirotor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/check.hpp"

namespace talon::sim {

double MultirotorState::Yaw_rad() const {
  const Eigen::Vector3d x_B_W = q_WB * Eigen::Vector3d::UnitX();
  return std::atan2(x_B_W.y(), x_B_W.x());
}

Multirotor::Multirotor(dWorldID world, const MultirotorParams& params, const Eigen::Vector3d& p_WB,
                       double yaw_rad, bool hovering)
    : params_(params) {
  TALON_SIM_CHECK(params.mass_kg > 0.0 && params.rotor_count >= 3);
  body_ = dBodyCreate(world);
  dMass mass;
  dMassSetParameters(&mass, params.mass_kg, 0, 0, 0, params.inertia_kgm2.x(),
                     params.inertia_kgm2.y(), params.inertia_kgm2.z(), 0, 0, 0);
  dBodySetMass(body_, &mass);
  dBodySetPosition(body_, p_WB.x(), p_WB.y(), p_WB.z());
  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  const dQuaternion q_ode = {q_WB.w(), q_WB.x(), q_WB.y(), q_WB.z()};
  dBodySetQuaternion(body_, q_ode);
  // Drag and the autopilot handle the vehicle's rotation; ODE's gyroscopic term stays on.
  dBodySetGyroscopicMode(body_, 1);

  const Eigen::Vector3d& box = params.collision_box_m;
  box_ = dCreateBox(nullptr, box.x(), box.y(), box.z());
  dGeomSetBody(box_, body_);
  spike_ = dCreateCapsule(nullptr, params.spike_radius_m, params.spike_length_m);
  dGeomSetBody(spike_, body_);
  // An ODE capsule lies along its local z; turn it onto body x and centre it on the spike.
  dMatrix3 R_B_spike;
  dRFromAxisAndAngle(R_B_spike, 0, 1, 0, std::numbers::pi / 2);
  dGeomSetOffsetRotation(spike_, R_B_spike);
  const Eigen::Vector3d centre_B =
      params.spike_base_B + Eigen::Vector3d(0.5 * params.spike_length_m, 0, 0);
  dGeomSetOffsetPosition(spike_, centre_B.x(), centre_B.y(), centre_B.z());
  spike_tip_ = dCreateSphere(nullptr, params.spike_tip_radius_m);
  dGeomSetBody(spike_tip_, body_);
  const Eigen::Vector3d tip_B = p_B_spike_tip();
  dGeomSetOffsetPosition(spike_tip_, tip_B.x(), tip_B.y(), tip_B.z());

  const double hover_speed_rad_s = std::sqrt(
      params.mass_kg * 9.81 / (params.rotor_count * params.thrust_coefficient_N_s2_per_rad2));
  for (int i = 0; i < params.rotor_count; ++i) {
    rotor_positions_B_.push_back(params.RotorPosition_B(i));
  }
  state_.rotor_speed_rad_s.assign(params.rotor_count, hovering ? hover_speed_rad_s : 0.0);
  state_.rotor_speed_command_rad_s = state_.rotor_speed_rad_s;
  ReadState();
}

Multirotor::~Multirotor() {
  dGeomDestroy(spike_tip_);
  dGeomDestroy(spike_);
  dGeomDestroy(box_);
}

Eigen::Vector3d Multirotor::p_B_spike_tip() const {
  return params_.spike_base_B + Eigen::Vector3d(params_.spike_length_m, 0, 0);
}

void Multirotor::SetRotorSpeedCommands(const std::vector<double>& omega_rad_s) {
  TALON_SIM_CHECK(static_cast<int>(omega_rad_s.size()) == params_.rotor_count);
  if (state_.motors_off) return;
  for (int i = 0; i < params_.rotor_count; ++i) {
    state_.rotor_speed_command_rad_s[i] =
        std::clamp(omega_rad_s[i], 0.0, params_.max_rotor_speed_rad_s);
  }
}

void Multirotor::CutMotors() {
  state_.motors_off = true;
  std::fill(state_.rotor_speed_command_rad_s.begin(), state_.rotor_speed_command_rad_s.end(), 0.0);
}

void Multirotor::MarkCrashed() {
  state_.crashed = true;
  CutMotors();
}

void Multirotor::ApplyForces(const Eigen::Vector3d& v_wind_W, double air_density_kgpm3,
                             double dt_s) {
  TALON_SIM_CHECK(dt_s > 0.0);
  // Exact discretisation of the first-order motor lag, stable for any dt.
  const double blend = 1.0 - std::exp(-dt_s / params_.motor_time_constant_s);
  const double kF = params_.thrust_coefficient_N_s2_per_rad2;
  const double kM = params_.drag_torque_coefficient_Nm_s2_per_rad2;
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d tau_B = Eigen::Vector3d::Zero();
  for (int i = 0; i < params_.rotor_count; ++i) {
    double& omega = state_.rotor_speed_rad_s[i];
    omega += (state_.rotor_speed_command_rad_s[i] - omega) * blend;
    const double thrust_N = kF * omega * omega;
    const Eigen::Vector3d& p_BR = rotor_positions_B_[i];
    f_B.z() += thrust_N;
    tau_B += p_BR.cross(Eigen::Vector3d(0, 0, thrust_N));
    tau_B.z() -= params_.RotorSpin(i) * kM * omega * omega;
  }

  const Eigen::Matrix3d R_WB = state_.q_WB.toRotationMatrix();
  const Eigen::Vector3d v_air_B = R_WB.transpose() * (state_.v_WB - v_wind_W);
  const Eigen::Vector3d quadratic_B =
      -0.5 * air_density_kgpm3 * params_.drag_coefficient *
      params_.drag_area_m2.cwiseProduct(v_air_B.cwiseAbs().cwiseProduct(v_air_B));
  const Eigen::Vector3d rotor_drag_B =
      -params_.rotor_drag_Ns_per_m * Eigen::Vector3d(v_air_B.x(), v_air_B.y(), 0.0);
  f_B += quadratic_B + rotor_drag_B;

  dBodyAddRelForce(body_, f_B.x(), f_B.y(), f_B.z());
  dBodyAddRelTorque(body_, tau_B.x(), tau_B.y(), tau_B.z());
}

void Multirotor::ReadState() {
  const dReal* p = dBodyGetPosition(body_);
  const dReal* v = dBodyGetLinearVel(body_);
  const dReal* q = dBodyGetQuaternion(body_);
  const dReal* w = dBodyGetAngularVel(body_);
  state_.p_WB = Eigen::Vector3d(p[0], p[1], p[2]);
  state_.v_WB = Eigen::Vector3d(v[0], v[1], v[2]);
  state_.q_WB = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  state_.w_WB_B = state_.q_WB.conjugate() * Eigen::Vector3d(w[0], w[1], w[2]);
  TALON_SIM_CHECK(state_.p_WB.allFinite() && state_.v_WB.allFinite());
}

double Multirotor::TotalThrust_N() const {
  double total_N = 0.0;
  for (const double omega : state_.rotor_speed_rad_s) {
    total_N += params_.thrust_coefficient_N_s2_per_rad2 * omega * omega;
  }
  return total_N;
}

Eigen::Isometry3d Multirotor::X_WB() const {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = state_.q_WB.toRotationMatrix();
  X_WB.translation() = state_.p_WB;
  return X_WB;
}

}  // namespace talon::sim
