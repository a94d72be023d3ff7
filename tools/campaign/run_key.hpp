#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace talon::tools {

/// 64-bit FNV-1a over bytes (offset basis 14695981039346656037, prime 1099511628211).
/// Chosen for being specified, portable and the same on every host and compiler, which
/// std::hash is not. It is NOT cryptographic: it detects a changed file, not a forged one.
std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t hash = 14695981039346656037ull);

/// A hash as 16 lower-case hex digits.
std::string HexHash(std::uint64_t hash);

/// The key a campaign run is stored under: FNV-1a over the tree file's bytes, the scenario
/// file's bytes, the seed, the Talon version and, when one is given, the mission
/// configuration's bytes and, when one is given, the detector's (its --detector text and, for a
/// model, the model file's bytes), each field preceded by its length so that no two different
/// inputs concatenate alike. 16 hex digits. Same inputs, same key, on any host; a rerun skips
/// keys already in runs.jsonl.
std::string RunKey(std::string_view tree_bytes, std::string_view scenario_bytes, std::uint64_t seed,
                   std::string_view talon_version, std::string_view mission_bytes = {},
                   std::string_view detector_bytes = {});

/// A file's bytes; throws CampaignError naming the file when it cannot be read.
std::string ReadFileBytes(const std::string& path, const std::string& what);

}  // namespace talon::tools
