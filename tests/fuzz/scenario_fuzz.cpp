// Fuzzes the scenario loader from text (sim::ParseScenario): tinyxml2, then every section's
// reader, the distributions drawn from the seed and the random placement of balloons. A
// ScenarioError is the expected rejection of bad input; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sim/scenario_error.hpp"
#include "sim/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    // A fixed seed: the same input must take the same path, or a crash would not reproduce.
    talon::sim::ParseScenario(std::string_view(reinterpret_cast<const char*>(data), size),
                              "fuzz.xml", std::uint64_t{1});
  } catch (const talon::sim::ScenarioError&) {
  }
  return 0;
}
