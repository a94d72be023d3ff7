#include "tools/campaign/run_key.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "tools/campaign/campaign_error.hpp"

namespace talon::tools {
namespace {

std::uint64_t HashField(std::uint64_t hash, std::string_view field) {
  const std::string length = std::to_string(field.size()) + ":";
  return Fnv1a64(field, Fnv1a64(length, hash));
}

}  // namespace

std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t hash) {
  constexpr std::uint64_t kPrime = 1099511628211ull;
  for (const char byte : bytes) {
    hash ^= static_cast<unsigned char>(byte);
    hash *= kPrime;
  }
  return hash;
}

std::string HexHash(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string RunKey(std::string_view tree_bytes, std::string_view scenario_bytes, std::uint64_t seed,
                   std::string_view talon_version, std::string_view mission_bytes,
                   std::string_view detector_bytes) {
  std::uint64_t hash = Fnv1a64("");
  hash = HashField(hash, tree_bytes);
  hash = HashField(hash, scenario_bytes);
  hash = HashField(hash, std::to_string(seed));
  hash = HashField(hash, talon_version);
  // Absent, it adds nothing: keys of campaigns flown without one stay as they were.
  if (!mission_bytes.empty()) hash = HashField(hash, mission_bytes);
  if (!detector_bytes.empty()) {
    // Marked apart from the mission field, so a detector without a mission configuration
    // never keys like a mission configuration of the same bytes.
    hash = HashField(hash, "detector");
    hash = HashField(hash, detector_bytes);
  }
  return HexHash(hash);
}

std::string ReadFileBytes(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CampaignError("cannot read the " + what + " file '" + path + "'");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace talon::tools
