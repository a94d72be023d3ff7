#include "tools/mission/world_model_config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <variant>

#include "bt/core/errors.hpp"

namespace talon::tools {
namespace {

using Params = nodes::WorldModel::Params;

struct Field {
  const char* key;
  std::variant<double Params::*, int Params::*> member;
};

// One row per WorldModel::Params field: a new field without a row here cannot be configured.
const std::vector<Field>& Fields() {
  static const std::vector<Field> fields = {
      {"gate_m", &Params::gate_m},
      {"sigma_floor_m", &Params::sigma_floor_m},
      {"popped_gate_m", &Params::popped_gate_m},
      {"max_range_m", &Params::max_range_m},
      {"merge_distance_m", &Params::merge_distance_m},
      {"team_popped_gate_m", &Params::team_popped_gate_m},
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

[[noreturn]] void Fail(const std::string& source, const std::string& what) {
  throw std::invalid_argument(source + ": world_model: " + what);
}

}  // namespace

std::vector<std::string> WorldModelParamKeys() {
  std::vector<std::string> keys;
  for (const Field& field : Fields())
    keys.emplace_back(field.key);
  return keys;
}

Params ParseWorldModelParams(const nlohmann::json& section, const std::string& source) {
  if (!section.is_object()) Fail(source, "expected an object of parameters, not " + section.dump());
  Params params;
  for (const auto& [key, value] : section.items()) {
    const auto row = std::find_if(Fields().begin(), Fields().end(),
                                  [&key](const Field& field) { return key == field.key; });
    if (row == Fields().end()) {
      Fail(source, "unknown parameter '" + key + "'" + bt::DidYouMean(key, WorldModelParamKeys()));
    }
    if (const auto* real = std::get_if<double Params::*>(&row->member)) {
      if (!value.is_number() || !std::isfinite(value.get<double>())) {
        Fail(source, key + " must be a finite number, not " + value.dump());
      }
      params.** real = value.get<double>();
    } else {
      if (!value.is_number_integer() || value.get<long long>() > std::numeric_limits<int>::max() ||
          value.get<long long>() < std::numeric_limits<int>::min()) {
        Fail(source, key + " must be a whole number, not " + value.dump());
      }
      params.*std::get<int Params::*>(row->member) = value.get<int>();
    }
  }
  try {
    const nodes::WorldModel accepts(params);
  } catch (const std::invalid_argument& error) {
    Fail(source, error.what());
  }
  return params;
}

nlohmann::json WorldModelParamsJson(const Params& params) {
  nlohmann::json json = nlohmann::json::object();
  for (const Field& field : Fields()) {
    std::visit([&](auto member) { json[field.key] = params.*member; }, field.member);
  }
  return json;
}

}  // namespace talon::tools
