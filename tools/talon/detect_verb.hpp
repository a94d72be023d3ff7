#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon detect IMAGE... [--camera WIDTHxHEIGHT@HFOV_DEG] [--colour red|green|white|
/// CONFIG] [--diameter M] [--json]`: runs the colour-and-shape detector and localisation
/// on image files and prints, per image, each balloon's box, range and camera-frame
/// position (x right, y down, z forward, metres), nearest first; JSON with --json. The
/// camera defaults to each image's size with a 90 degree field of view; --colour takes a
/// comma-separated list of presets (default red,green,white) or a detector config file
/// (YAML or JSON, see ColourAndShapeDetectorParams::FromFile). Unreadable images and bad
/// options fail with a message and a non-zero exit, before anything is printed.
void AddDetectVerb(CLI::App& app);

}  // namespace talon::tools
