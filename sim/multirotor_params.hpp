#pragma once

#include <Eigen/Core>

namespace talon::sim {

/// Immutable physical parameters of a multirotor; defaults are a DJI M600-class hexacopter
/// (9.5 kg, six rotors on 0.57 m arms, thrust to weight about 2, 40 ms motor lag).
/// Rotor i sits at azimuth `first_rotor_azimuth_rad + i * 2 pi / rotor_count` in the body
/// x-y plane and spins counter-clockwise (seen from above) for even i, clockwise for odd i.
struct MultirotorParams {
  double mass_kg = 9.5;
  /// Principal moments of inertia about the body axes (x forward, y left, z up).
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d(0.45, 0.45, 0.80);
  int rotor_count = 6;
  double arm_length_m = 0.57;
  double first_rotor_azimuth_rad = 0.5235987755982988;  // 30 deg: an X layout
  /// Thrust per rotor = thrust_coefficient * omega^2.
  double thrust_coefficient_N_s2_per_rad2 = 1.03e-4;
  /// Reaction torque per rotor = drag_torque_coefficient * omega^2, opposing its spin.
  double drag_torque_coefficient_Nm_s2_per_rad2 = 1.6e-6;
  double max_rotor_speed_rad_s = 550.0;
  /// First-order lag from commanded to actual rotor speed.
  double motor_time_constant_s = 0.04;
  /// Quadratic body drag, F = -0.5 * rho * Cd * A * |v| * v per body axis, v the airspeed.
  Eigen::Vector3d drag_area_m2 = Eigen::Vector3d(0.25, 0.25, 0.80);
  double drag_coefficient = 1.0;
  /// Linear rotor drag (blade flapping), F = -c * v_horizontal, per unit of airspeed.
  double rotor_drag_Ns_per_m = 0.3;
  /// Collision box around the airframe, propeller disc and landing gear, centred on the body
  /// origin: landed, the body origin is half its height above the ground.
  Eigen::Vector3d collision_box_m = Eigen::Vector3d(1.5, 1.5, 0.6);
  /// The spike: a capsule along body x from `spike_base_B` forward by `spike_length_m`.
  Eigen::Vector3d spike_base_B = Eigen::Vector3d(0.75, 0.0, 0.0);
  double spike_length_m = 1.0;
  double spike_radius_m = 0.015;
  /// The sharp end: a sphere of this radius at the spike's far end. Only it pops a balloon.
  double spike_tip_radius_m = 0.02;
  /// A touch-down faster than this is a crash rather than a landing.
  double max_landing_speed_m_s = 2.5;

  /// The M600-class defaults above.
  static MultirotorParams M600() { return MultirotorParams{}; }
  /// Position of rotor i's hub in the body frame.
  Eigen::Vector3d RotorPosition_B(int i) const;
  /// +1 for a rotor spinning counter-clockwise seen from above (its reaction torque on the
  /// body is clockwise, -z), -1 for clockwise.
  int RotorSpin(int i) const { return i % 2 == 0 ? 1 : -1; }
  /// Largest total thrust the rotors can give.
  double MaxTotalThrust_N() const;
};

}  // namespace talon::sim
