#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon plan`: plans one UAV's lawn-mower search of an arena and prints its path
/// length, lane spacing, expected search time and covered fraction; `--svg OUT.svg` draws
/// it. Until a scenario file exists the arena, altitude, speed and camera come from options,
/// with MBZIRC 2020 Challenge 1 defaults (100 x 40 m arena less 5 m = 90 x 30 m search area,
/// 4 m, 2 m/s, 640x480 at 90 degrees). Bad options fail with a message and a non-zero exit.
void AddPlanVerb(CLI::App& app);

}  // namespace talon::tools
