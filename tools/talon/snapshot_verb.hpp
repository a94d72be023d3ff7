#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon snapshot --scenario FILE [--seed N] [--uav K] [--time T] [--camera NAME]
/// -o FRAME.png`: runs the scenario (UAVs holding still) to T seconds and writes what UAV K's
/// camera (0-based; default the first UAV's forward camera) sees then. Needs talon_sim and
/// OpenCV's imgcodecs linked into `talon`.
void AddSnapshotVerb(CLI::App& app);

}  // namespace talon::tools
