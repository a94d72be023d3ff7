#include "control/frames/angles.hpp"

#include <cmath>
#include <numbers>

namespace talon::control {

double WrapAngle(double angle_rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle_rad + std::numbers::pi, two_pi);
  if (wrapped < 0.0) wrapped += two_pi;
  return wrapped - std::numbers::pi;
}

}  // namespace talon::control
