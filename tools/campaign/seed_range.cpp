#include "tools/campaign/seed_range.hpp"

#include <string_view>

#include "tools/campaign/campaign_error.hpp"
#include "tools/campaign/whole_number.hpp"

namespace talon::tools {
namespace {

[[noreturn]] void BadRange(const std::string& text, const std::string& why) {
  throw CampaignError("bad seed range '" + text + "': " + why +
                      " (expected A..B, whole numbers with A <= B, e.g. 1..200)");
}

std::uint64_t ParseSeed(const std::string& text, std::string_view part) {
  if (part.empty()) BadRange(text, "a bound is missing");
  std::uint64_t value = 0;
  const std::errc error = ParseWholeNumber(part, value);
  if (error == std::errc::result_out_of_range) {
    BadRange(text, "'" + std::string(part) + "' is too large for a seed");
  }
  if (error != std::errc()) {
    BadRange(text, "'" + std::string(part) + "' is not a whole number");
  }
  return value;
}

}  // namespace

std::vector<std::uint64_t> SeedRange::Seeds() const {
  std::vector<std::uint64_t> seeds;
  seeds.reserve(Count());
  for (std::uint64_t seed = first;; ++seed) {
    seeds.push_back(seed);
    if (seed == last) break;
  }
  return seeds;
}

SeedRange ParseSeedRange(const std::string& text) {
  const std::size_t dots = text.find("..");
  if (dots == std::string::npos) BadRange(text, "no '..'");
  const std::string_view view(text);
  SeedRange range;
  range.first = ParseSeed(text, view.substr(0, dots));
  range.last = ParseSeed(text, view.substr(dots + 2));
  if (range.first > range.last) BadRange(text, "the first seed is after the last");
  if (range.last - range.first >= kMaxCampaignSeeds) {
    BadRange(text, "more than " + std::to_string(kMaxCampaignSeeds) + " seeds");
  }
  return range;
}

}  // namespace talon::tools
