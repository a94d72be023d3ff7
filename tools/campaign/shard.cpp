#include "tools/campaign/shard.hpp"

#include <string_view>

#include "tools/campaign/campaign_error.hpp"
#include "tools/campaign/whole_number.hpp"

namespace talon::tools {
namespace {

[[noreturn]] void BadShard(const std::string& text, const std::string& why) {
  throw CampaignError("bad shard '" + text + "': " + why +
                      " (expected K/N with 1 <= K <= N, e.g. 2/8)");
}

int ParsePart(const std::string& text, std::string_view part) {
  int value = 0;
  if (ParseWholeNumber(part, value) != std::errc()) {
    BadShard(text, "'" + std::string(part) + "' is not a whole number");
  }
  return value;
}

}  // namespace

std::vector<std::uint64_t> Shard::Share(const std::vector<std::uint64_t>& all) const {
  const auto n = static_cast<std::int64_t>(all.size());
  const std::int64_t begin = (index - 1) * n / count;
  const std::int64_t end = index * n / count;
  return {all.begin() + begin, all.begin() + end};
}

Shard ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) BadShard(text, "no '/'");
  const std::string_view view(text);
  Shard shard;
  shard.index = ParsePart(text, view.substr(0, slash));
  shard.count = ParsePart(text, view.substr(slash + 1));
  if (shard.count < 1) BadShard(text, "N must be at least 1");
  if (shard.index < 1 || shard.index > shard.count) {
    BadShard(text, "shard " + std::to_string(shard.index) + " is out of range 1.." +
                       std::to_string(shard.count));
  }
  return shard;
}

}  // namespace talon::tools
