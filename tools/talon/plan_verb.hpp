#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon plan`: plans one UAV's lawn-mower search of an arena and prints its path
/// length, lane spacing, expected search time and covered fraction; `--svg OUT.svg` draws
/// it. `--scenario FILE` (sim/SCENARIO_FORMAT.md, `--seed N` as for the simulator) gives the
/// arena box, the fence ceiling (the arena's height) and the camera (resolution, horizontal
/// field of view of the first UAV's "forward" camera); without it, and for whatever the
/// scenario does not hold (margin, altitude, speed, detection range), options give them,
/// with MBZIRC 2020 Challenge 1 defaults (100 x 40 m arena less 5 m = 90 x 30 m search area,
/// 4 m, 2 m/s, 640x480 at 90 degrees). An option given explicitly overrides the scenario.
/// Bad options fail with a message and a non-zero exit; a bad scenario with the loader's
/// "file:line: ..." message.
void AddPlanVerb(CLI::App& app);

}  // namespace talon::tools
