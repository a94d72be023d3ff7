#pragma once

#include <optional>
#include <random>

#include "sim/multirotor_state.hpp"
#include "sim/rangefinder_params.hpp"

namespace talon::sim {

/// The downward rangefinder of RangefinderParams. The caller decides when a reading is due.
class Rangefinder {
 public:
  Rangefinder(const RangefinderParams& params, std::mt19937_64 noise);

  /// The range from the body origin along body -z to the floor, with noise; nothing when the
  /// beam points at or above the horizon or the range is outside the sensor's span.
  std::optional<double> Measure(const MultirotorState& truth);
  const RangefinderParams& params() const { return params_; }

 private:
  RangefinderParams params_;
  std::mt19937_64 noise_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
};

}  // namespace talon::sim
