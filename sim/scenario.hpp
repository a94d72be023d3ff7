#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/arena_spec.hpp"
#include "sim/balloon_spec.hpp"
#include "sim/comms_spec.hpp"
#include "sim/distractor_spec.hpp"
#include "sim/drawn_value.hpp"
#include "sim/expectation_spec.hpp"
#include "sim/fault_spec.hpp"
#include "sim/lighting_spec.hpp"
#include "sim/uav_spec.hpp"
#include "sim/wind_params.hpp"

namespace talon::sim {

/// Everything a World is built from, fully resolved: balloons placed "at random" are
/// already placed (from the seed) when a Scenario exists, so a Scenario and its seed name
/// one run exactly. Build one in code, or load one with LoadScenario (sim/scenario_loader).
struct Scenario {
  std::string name = "unnamed";
  /// Where it was loaded from, for messages; empty when built in code.
  std::string source_path;
  /// Seeds every noise source of the run (wind, GNSS, IMU, cameras, depth).
  std::uint64_t seed = 1;
  /// The fixed physics step (1 to 4 ms).
  double step_s = 0.002;
  double time_limit_s = 900.0;
  ArenaSpec arena;
  WindParams wind;
  std::vector<BalloonSpec> balloons;
  std::vector<UavSpec> uavs = {UavSpec{}};
  std::vector<DistractorSpec> distractors;
  /// The sun and the sky the cameras see.
  LightingSpec lighting;
  FaultSpec faults;
  /// The radio between the UAVs and their task manager (used when several UAVs fly).
  CommsSpec comms;
  /// What `talon test` asserts about a mission flown here; empty for a plain scenario.
  std::vector<ExpectationSpec> expectations;
  /// The values the file gave as distributions, as drawn for this seed, in file order.
  std::vector<DrawnValue> drawn;
};

}  // namespace talon::sim
