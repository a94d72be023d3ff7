#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "bt/core/errors.hpp"

namespace talon::tools {

/// One key of a mission configuration section and the field of Params it sets.
template <class Params>
struct ParamField {
  const char* key;
  std::variant<double Params::*, int Params::*, bool Params::*> member;
};

/// The keys of a section, in the table's order.
template <class Params>
std::vector<std::string> ParamKeys(const std::vector<ParamField<Params>>& fields) {
  std::vector<std::string> keys;
  for (const ParamField<Params>& field : fields)
    keys.emplace_back(field.key);
  return keys;
}

/// Sets the fields of params the section's keys name (an absent key keeps its value). Throws
/// std::invalid_argument "<source>: <section_name>: ..." for a section that is not an object,
/// an unknown key (naming the nearest known one), or a value of the wrong kind: a finite number,
/// a whole number that fits an int, or true/false, as the field is. Range checks are the caller's:
/// the code that uses the parameters knows them.
template <class Params>
void ApplyParamSection(const nlohmann::json& section, const std::string& source,
                       const std::string& section_name,
                       const std::vector<ParamField<Params>>& fields, Params& params) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(source + ": " + section_name + ": " + what);
  };
  if (!section.is_object()) fail("expected an object of parameters, not " + section.dump());
  for (auto item = section.begin(); item != section.end(); ++item) {
    const std::string& key = item.key();
    const nlohmann::json& value = item.value();
    const auto row = std::find_if(fields.begin(), fields.end(),
                                  [&key](const auto& field) { return key == field.key; });
    if (row == fields.end()) {
      fail("unknown parameter '" + key + "'" + bt::DidYouMean(key, ParamKeys(fields)));
    }
    if (const auto* real = std::get_if<double Params::*>(&row->member)) {
      if (!value.is_number() || !std::isfinite(value.get<double>())) {
        fail(key + " must be a finite number, not " + value.dump());
      }
      params.** real = value.get<double>();
    } else if (const auto* flag = std::get_if<bool Params::*>(&row->member)) {
      if (!value.is_boolean()) fail(key + " must be true or false, not " + value.dump());
      params.** flag = value.get<bool>();
    } else {
      if (!value.is_number_integer() || value.get<long long>() > std::numeric_limits<int>::max() ||
          value.get<long long>() < std::numeric_limits<int>::min()) {
        fail(key + " must be a whole number, not " + value.dump());
      }
      params.*std::get<int Params::*>(row->member) = value.get<int>();
    }
  }
}

/// Every field of the table with its value, for traces and summaries.
template <class Params>
nlohmann::json ParamSectionJson(const std::vector<ParamField<Params>>& fields,
                                const Params& params) {
  nlohmann::json json = nlohmann::json::object();
  for (const ParamField<Params>& field : fields) {
    std::visit([&](auto member) { json[field.key] = params.*member; }, field.member);
  }
  return json;
}

}  // namespace talon::tools
