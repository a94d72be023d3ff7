#include "tools/viewer/trace_record.hpp"

namespace talon::viewer {

bool NestsTooDeeply(std::string_view line) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_string) {
      if (c == '\\') {
        ++i;  // the escaped character, whatever it is, cannot end the string
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxRecordNesting) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

nlohmann::json ParseRecord(std::string_view line) {
  if (NestsTooDeeply(line)) return nlohmann::json(nlohmann::json::value_t::discarded);
  return nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
}

std::string StringField(const nlohmann::json& record, std::string_view key, std::string fallback) {
  if (!record.is_object()) return fallback;
  const auto field = record.find(key);
  return field != record.end() && field->is_string() ? field->get<std::string>() : fallback;
}

}  // namespace talon::viewer
