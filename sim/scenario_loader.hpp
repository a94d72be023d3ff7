#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "sim/scenario.hpp"

namespace talon::sim {

/// Loads a scenario file (format: sim/SCENARIO_FORMAT.md), places its random balloons from
/// the seed (the file's, or `seed` when given) and checks every value. Throws ScenarioError
/// ("file:line: what; expected ...") on the first problem, before any simulation starts.
Scenario LoadScenario(const std::string& path, std::optional<std::uint64_t> seed = std::nullopt);

/// The same for XML already in memory; source_name stands for the file in messages.
Scenario ParseScenario(std::string_view xml, const std::string& source_name,
                       std::optional<std::uint64_t> seed = std::nullopt);

}  // namespace talon::sim
