#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nodes/world_model/world_model.hpp"

namespace talon::tools {

/// The "world_model" section of a mission configuration: how the UAV weighs what it sees
/// (association gates, the depth and parallax tests that tell clutter from balloons). Each key
/// is a field of nodes::WorldModel::Params, documented there, with its default; an absent key
/// keeps the default, e.g. {"parallax_refute_ratio": 1.8, "max_range_m": 12}.
/// Throws std::invalid_argument naming `source` and the key: an unknown key (with the nearest
/// known one), a value of the wrong type, or values WorldModel refuses.
nodes::WorldModel::Params ParseWorldModelParams(const nlohmann::json& section,
                                                const std::string& source);

/// Every field with its value, for traces and summaries.
nlohmann::json WorldModelParamsJson(const nodes::WorldModel::Params& params);

/// The keys ParseWorldModelParams knows, in declaration order.
std::vector<std::string> WorldModelParamKeys();

}  // namespace talon::tools
