#pragma once

#include <stdexcept>

namespace talon::tools {

/// Bad campaign input or a damaged results folder: a seed range or shard that does not parse,
/// a runs.jsonl line that is not a run row, shards that disagree. The message is ready for the
/// user and names the file and line when there is one.
class CampaignError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace talon::tools
