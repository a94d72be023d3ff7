#include "sim/xml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include "sim/scenario_error.hpp"

namespace talon::sim {
namespace {

int EditDistance(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names)
    out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::string FormatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

}  // namespace

std::string XmlReader::Nearest(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  int best_distance = 1 << 30;
  for (const std::string& candidate : candidates) {
    // A name missing its unit suffix ("yaw" for "yaw_deg") is the likeliest slip of all.
    const bool prefix = candidate.starts_with(name) || name.starts_with(candidate);
    const int distance = EditDistance(name, candidate) - (prefix ? 1000 : 0);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

void XmlReader::Fail(const tinyxml2::XMLElement& element, const std::string& what) const {
  throw ScenarioError(file_, element.GetLineNum(), what);
}

void XmlReader::CheckAttributes(const tinyxml2::XMLElement& element,
                                std::initializer_list<std::string_view> allowed) const {
  const std::vector<std::string> names(allowed.begin(), allowed.end());
  for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
    if (std::find(names.begin(), names.end(), a->Name()) != names.end()) continue;
    Fail(element, "unknown attribute '" + std::string(a->Name()) + "' on <" + element.Name() +
                      ">; expected one of: " + JoinNames(names) + "; did you mean '" +
                      Nearest(a->Name(), names) + "'?");
  }
}

void XmlReader::CheckChildren(const tinyxml2::XMLElement& element,
                              std::initializer_list<std::string_view> allowed) const {
  const std::vector<std::string> names(allowed.begin(), allowed.end());
  for (const tinyxml2::XMLElement* child = element.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    if (std::find(names.begin(), names.end(), child->Name()) != names.end()) continue;
    Fail(*child, "unknown element <" + std::string(child->Name()) + "> in <" + element.Name() +
                     ">; expected one of: " + JoinNames(names) + "; did you mean <" +
                     Nearest(child->Name(), names) + ">?");
  }
}

double XmlReader::Number(const tinyxml2::XMLElement& element, const char* name, double fallback,
                         double min, double max) const {
  if (element.Attribute(name) == nullptr) return fallback;
  return Parse(element, name, min, max, /*allow_distribution=*/true);
}

double XmlReader::FixedNumber(const tinyxml2::XMLElement& element, const char* name,
                              double fallback, double min, double max) const {
  if (element.Attribute(name) == nullptr) return fallback;
  return Parse(element, name, min, max, /*allow_distribution=*/false);
}

double XmlReader::Parse(const tinyxml2::XMLElement& element, const char* name, double min,
                        double max, bool allow_distribution) const {
  const std::string_view text(element.Attribute(name));
  const bool distribution =
      text.find("..") != std::string_view::npos || text.starts_with("normal(");
  if (!distribution) return ParseOne(element, name, text, min, max);
  if (!allow_distribution) {
    Fail(element, std::string("attribute ") + name + "=\"" + std::string(text) + "\" on <" +
                      element.Name() + "> must be one number, not a distribution");
  }
  if (draws_ == nullptr) {
    Fail(element, std::string("attribute ") + name + "=\"" + std::string(text) + "\" on <" +
                      element.Name() + "> cannot be a distribution here; expected a number");
  }
  const double value = Draw(element, name, text, min, max);
  if (drawn_ != nullptr) {
    drawn_->push_back({element.Name(), name, std::string(text), value, element.GetLineNum()});
  }
  return value;
}

double XmlReader::ParseOne(const tinyxml2::XMLElement& element, const char* name,
                           std::string_view text, double min, double max) const {
  while (!text.empty() && text.front() == ' ')
    text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ')
    text.remove_suffix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  const std::string quoted = std::string("attribute ") + name + "=\"" + element.Attribute(name) +
                             "\" on <" + element.Name() + ">";
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    Fail(element, quoted + " is not a number; expected a number, \"A..B\" or \"normal(M, S)\"");
  }
  if (value < min || value > max) {
    Fail(element,
         quoted + " is out of range; expected " + FormatNumber(min) + " to " + FormatNumber(max));
  }
  return value;
}

double XmlReader::Draw(const tinyxml2::XMLElement& element, const char* name, std::string_view text,
                       double min, double max) const {
  const std::string quoted = std::string("attribute ") + name + "=\"" + std::string(text) +
                             "\" on <" + element.Name() + ">";
  if (text.starts_with("normal(")) {
    const std::size_t comma = text.find(',');
    if (!text.ends_with(")") || comma == std::string_view::npos) {
      Fail(element, quoted + " is not a distribution; expected \"normal(M, S)\"");
    }
    const double mean = ParseOne(element, name, text.substr(7, comma - 7), min, max);
    const double std_dev =
        ParseOne(element, name, text.substr(comma + 1, text.size() - comma - 2), 0.0, 1e9);
    std::normal_distribution<double> normal(mean, std_dev);
    // A truncated Gaussian: the mean lies in range, so a draw lands there within a few tries.
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const double value = normal(*draws_);
      if (value >= min && value <= max) return value;
    }
    return mean;
  }
  const std::size_t dots = text.find("..");
  const double low = ParseOne(element, name, text.substr(0, dots), min, max);
  const double high = ParseOne(element, name, text.substr(dots + 2), min, max);
  if (high < low) {
    Fail(element, quoted + " is an empty range; expected \"A..B\" with A <= B");
  }
  return std::uniform_real_distribution<double>(low, high)(*draws_);
}

int XmlReader::Integer(const tinyxml2::XMLElement& element, const char* name, int fallback, int min,
                       int max) const {
  if (element.Attribute(name) == nullptr) return fallback;
  const double value = Parse(element, name, min, max, /*allow_distribution=*/false);
  if (value != std::floor(value)) {
    Fail(element,
         std::string("attribute ") + name + " on <" + element.Name() + "> must be a whole number");
  }
  return static_cast<int>(value);
}

bool XmlReader::Boolean(const tinyxml2::XMLElement& element, const char* name,
                        bool fallback) const {
  return Choice(element, name, fallback ? "true" : "false", {"true", "false"}) == "true";
}

std::string XmlReader::Text(const tinyxml2::XMLElement& element, const char* name,
                            const std::string& fallback) const {
  const char* text = element.Attribute(name);
  return text == nullptr ? fallback : std::string(text);
}

std::string XmlReader::Choice(const tinyxml2::XMLElement& element, const char* name,
                              const std::string& fallback,
                              const std::vector<std::string>& choices) const {
  const std::string value = Text(element, name, fallback);
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
  Fail(element, std::string("attribute ") + name + "=\"" + value + "\" on <" + element.Name() +
                    ">; expected one of: " + JoinNames(choices) + "; did you mean '" +
                    Nearest(value, choices) + "'?");
}

Colour XmlReader::ColourValue(const tinyxml2::XMLElement& element, const char* name,
                              const Colour& fallback) const {
  static const std::map<std::string, Colour> kNamed = {
      {"black", {0, 0, 0}},       {"blue", {30, 60, 200}},    {"green", {30, 160, 60}},
      {"orange", {240, 130, 20}}, {"purple", {130, 40, 160}}, {"red", {200, 30, 30}},
      {"white", {240, 240, 240}}, {"yellow", {230, 210, 30}}};
  const char* text = element.Attribute(name);
  if (text == nullptr) return fallback;
  const std::string value(text);
  if (const auto named = kNamed.find(value); named != kNamed.end()) return named->second;
  const bool hex = value.size() == 7 && value[0] == '#' &&
                   std::all_of(value.begin() + 1, value.end(),
                               [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
  if (!hex) {
    std::vector<std::string> names;
    for (const auto& [known, colour] : kNamed)
      names.push_back(known);
    Fail(element, std::string("attribute ") + name + "=\"" + value + "\" on <" + element.Name() +
                      "> is not a colour; expected #rrggbb or one of: " + JoinNames(names));
  }
  const int rgb = std::stoi(value.substr(1), nullptr, 16);
  return Colour{(rgb >> 16) & 0xff, (rgb >> 8) & 0xff, rgb & 0xff};
}

}  // namespace talon::sim
