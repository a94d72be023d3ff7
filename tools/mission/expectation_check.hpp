#pragma once

#include <string>
#include <vector>

#include "sim/expectation_spec.hpp"
#include "tools/mission/mission_summary.hpp"

namespace talon::tools {

/// Checks a flown mission against the `<expect>` elements of its scenario and returns one
/// sentence per check that does not hold, each starting with the element's "file:line: "
/// ("scenario.xml:30: expected all balloons popped by 360 s: last pop at 402.1 s"). An empty
/// list means every expectation holds. `source_path` names the scenario file in messages.
std::vector<std::string> CheckExpectations(const MissionSummary& summary,
                                           const std::vector<sim::ExpectationSpec>& expectations,
                                           const std::string& source_path);

}  // namespace talon::tools
