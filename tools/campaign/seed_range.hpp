#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace talon::tools {

/// The seeds of a campaign, `first..last` inclusive, as `--seeds A..B` gives them.
struct SeedRange {
  std::uint64_t first = 0;
  std::uint64_t last = 0;

  std::uint64_t Count() const { return last - first + 1; }
  std::vector<std::uint64_t> Seeds() const;
};

/// The most seeds one campaign takes: a guard against a typo such as 1..10000000000.
inline constexpr std::uint64_t kMaxCampaignSeeds = 1'000'000;

/// Parses "A..B" (whole numbers, A <= B, at most kMaxCampaignSeeds seeds). Throws
/// CampaignError quoting the text and what was expected.
SeedRange ParseSeedRange(const std::string& text);

}  // namespace talon::tools
