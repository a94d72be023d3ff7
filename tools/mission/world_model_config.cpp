#include "tools/mission/world_model_config.hpp"

#include <stdexcept>

#include "tools/mission/param_section.hpp"

namespace talon::tools {
namespace {

using Params = nodes::WorldModel::Params;

// One row per WorldModel::Params field: a new field without a row here cannot be configured.
const std::vector<ParamField<Params>>& Fields() {
  static const std::vector<ParamField<Params>> fields = {
      {"gate_m", &Params::gate_m},
      {"sigma_floor_m", &Params::sigma_floor_m},
      {"popped_gate_m", &Params::popped_gate_m},
      {"max_range_m", &Params::max_range_m},
      {"merge_distance_m", &Params::merge_distance_m},
      {"team_popped_gate_m", &Params::team_popped_gate_m},
      {"same_popped_balloon_m", &Params::same_popped_balloon_m},
      {"place_within_m", &Params::place_within_m},
      {"place_step_m", &Params::place_step_m},
      {"max_places", &Params::max_places},
      {"refuted_after", &Params::refuted_after},
      {"parallax_min_span_deg", &Params::parallax_min_span_deg},
      {"parallax_refute_ratio", &Params::parallax_refute_ratio},
      {"parallax_agree_ratio", &Params::parallax_agree_ratio},
      {"parallax_forget_after_s", &Params::parallax_forget_after_s},
      {"clutter_ray_tolerance_m", &Params::clutter_ray_tolerance_m},
      {"clutter_ray_fraction", &Params::clutter_ray_fraction},
  };
  return fields;
}

}  // namespace

std::vector<std::string> WorldModelParamKeys() {
  return ParamKeys(Fields());
}

Params ParseWorldModelParams(const nlohmann::json& section, const std::string& source) {
  Params params;
  ApplyParamSection(section, source, "world_model", Fields(), params);
  try {
    const nodes::WorldModel accepts(params);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(source + ": world_model: " + error.what());
  }
  return params;
}

nlohmann::json WorldModelParamsJson(const Params& params) {
  return ParamSectionJson(Fields(), params);
}

}  // namespace talon::tools
