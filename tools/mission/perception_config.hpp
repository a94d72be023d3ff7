#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "perception/pipeline/balloon_pipeline.hpp"

namespace talon::tools {

/// The sections of a mission configuration that tune perception, each a key per field of a
/// perception parameter struct (documented there with its default):
///   "detector"   ColourAndShapeDetectorParams' scalars (its colours come from balloon_colours)
///   "tracker"    BoxTrackerParams' scalars
///   "box_filter" BoxKalmanParams (the tracker's constant-velocity filter)
///   "localiser"  BalloonLocaliserParams (the balloon's diameter, depth fusion, outlines)
/// e.g. {"tracker": {"min_hits": 2}, "localiser": {"diameter_m": 0.5}}.
const std::vector<std::string>& PerceptionSectionNames();

/// Applies one of those sections over params. Throws std::invalid_argument naming `source`,
/// the section and the key: an unknown key (with the nearest known one), a value of the wrong
/// kind, or one the perception code refuses.
void ApplyPerceptionSection(const std::string& section_name, const nlohmann::json& section,
                            const std::string& source, perception::BalloonPipelineParams& params);

/// Every section's fields with their values, for traces and summaries:
/// {"detector": {...}, "tracker": {...}, ...}.
nlohmann::json PerceptionParamsJson(const perception::BalloonPipelineParams& params);

/// The keys a section knows, in declaration order (empty for an unknown section).
std::vector<std::string> PerceptionParamKeys(const std::string& section_name);

}  // namespace talon::tools
