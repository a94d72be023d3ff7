#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon dataset --out DIR --count N --seed S [--size WxH] [--hfov DEG]`: renders a
/// labelled balloon data set with the simulator's camera (tools/dataset/README.md). Exit 0
/// written, 2 bad arguments or an --out holding another data set, 1 a write failure.
void AddDatasetVerb(CLI::App& app);

}  // namespace talon::tools
