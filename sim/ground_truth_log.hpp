#pragma once

#include <string>

#include "sim/ground_truth.hpp"
#include "sim/sim_event.hpp"

namespace talon::sim {

/// Formats ground truth and events as one JSON object a line, with fixed-point numbers
/// (micrometre, microsecond resolution), so that the same run gives the same bytes.
class GroundTruthLog {
 public:
  /// {"t":..,"wind":[..],"uavs":[{"name":..,"p_WB":[..],..}],"balloons":[..]}
  static std::string FormatSnapshot(const GroundTruth& truth);
  /// {"t":..,"event":"pop","uav":0,"balloon":3,"cause":"none"}
  static std::string FormatEvent(const SimEvent& event);
};

}  // namespace talon::sim
