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
  const char* text = element.Attribute(name);
  if (text == nullptr) return fallback;
  double value = 0.0;
  const std::string_view view(text);
  const auto [end, error] = std::from_chars(view.data(), view.data() + view.size(), value);
  if (error != std::errc() || end != view.data() + view.size() || !std::isfinite(value)) {
    Fail(element, std::string("attribute ") + name + "=\"" + text + "\" on <" + element.Name() +
                      "> is not a number");
  }
  if (value < min || value > max) {
    Fail(element, std::string("attribute ") + name + "=\"" + text + "\" on <" + element.Name() +
                      "> is out of range; expected " + FormatNumber(min) + " to " +
                      FormatNumber(max));
  }
  return value;
}

int XmlReader::Integer(const tinyxml2::XMLElement& element, const char* name, int fallback, int min,
                       int max) const {
  const double value = Number(element, name, fallback, min, max);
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
