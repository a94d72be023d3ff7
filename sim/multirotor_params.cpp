#include "sim/multirotor_params.hpp"

#include <cmath>
#include <numbers>

namespace talon::sim {

Eigen::Vector3d MultirotorParams::RotorPosition_B(int i) const {
  const double azimuth_rad = first_rotor_azimuth_rad + 2.0 * std::numbers::pi * i / rotor_count;
  return Eigen::Vector3d(arm_length_m * std::cos(azimuth_rad), arm_length_m * std::sin(azimuth_rad),
                         0.0);
}

double MultirotorParams::MaxTotalThrust_N() const {
  return rotor_count * thrust_coefficient_N_s2_per_rad2 * max_rotor_speed_rad_s *
         max_rotor_speed_rad_s;
}

}  // namespace talon::sim
