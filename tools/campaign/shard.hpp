#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace talon::tools {

/// `--shard K/N`: this process flies the K-th of N fixed, contiguous shares of the seeds.
/// Seed i of n (0-based, in order) belongs to shard K when
/// floor((K-1) * n / N) <= i < floor(K * n / N), so the shares differ in size by at most one
/// seed, cover every seed once, and depend only on the range and N (not on -j or the host).
struct Shard {
  int index = 1;  ///< K, 1-based.
  int count = 1;  ///< N.

  /// The seeds of `all` (in order) that are this shard's share.
  std::vector<std::uint64_t> Share(const std::vector<std::uint64_t>& all) const;
};

/// Parses "K/N" with 1 <= K <= N. Throws CampaignError quoting the text and what was expected.
Shard ParseShard(const std::string& text);

}  // namespace talon::tools
