#include "sim/scenario_loader.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "sim/scenario_error.hpp"
#include "sim/scenario_placement.hpp"
#include "sim/scenario_sections.hpp"
#include "sim/seeding.hpp"
#include "sim/xml_reader.hpp"

namespace talon::sim {
namespace {

using tinyxml2::XMLElement;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kBig = 1e9;

void ReadArena(const XmlReader& xml, const XMLElement& e, ArenaSpec& arena) {
  xml.CheckAttributes(e, {"length_m", "width_m", "height_m", "net_mesh_m", "net_cord_m"});
  xml.CheckChildren(e, {"takeoff_zone"});
  arena.length_m = xml.Number(e, "length_m", arena.length_m, 1.0, 10000.0);
  arena.width_m = xml.Number(e, "width_m", arena.width_m, 1.0, 10000.0);
  arena.height_m = xml.Number(e, "height_m", arena.height_m, 1.0, 1000.0);
  arena.net_mesh_m = xml.Number(e, "net_mesh_m", arena.net_mesh_m, 0.02, 5.0);
  arena.net_cord_m = xml.Number(e, "net_cord_m", arena.net_cord_m, 0.001, 0.5 * arena.net_mesh_m);
  if (const XMLElement* zone = e.FirstChildElement("takeoff_zone")) {
    xml.CheckAttributes(*zone, {"x_m", "y_m", "length_m", "width_m"});
    arena.takeoff_min_W = {xml.Number(*zone, "x_m", arena.takeoff_min_W.x(), -kBig, kBig),
                           xml.Number(*zone, "y_m", arena.takeoff_min_W.y(), -kBig, kBig)};
    arena.takeoff_size_m = {xml.Number(*zone, "length_m", arena.takeoff_size_m.x(), 0.5, kBig),
                            xml.Number(*zone, "width_m", arena.takeoff_size_m.y(), 0.5, kBig)};
    const Eigen::Vector2d far = arena.takeoff_min_W + arena.takeoff_size_m;
    if (!arena.Contains(arena.takeoff_min_W) || !arena.Contains(far)) {
      xml.Fail(*zone, "the take-off zone reaches outside the arena [0, " +
                          std::to_string(arena.length_m) + "] x [0, " +
                          std::to_string(arena.width_m) + "]");
    }
  }
}

void ReadLighting(const XmlReader& xml, const XMLElement& e, LightingSpec& lighting) {
  xml.CheckAttributes(e, {"sun_azimuth_deg", "sun_elevation_deg", "sun_intensity", "ambient",
                          "sky_zenith", "sky_horizon"});
  lighting.sun_azimuth_rad =
      kDeg * xml.Number(e, "sun_azimuth_deg", lighting.sun_azimuth_rad / kDeg, -360.0, 360.0);
  lighting.sun_elevation_rad =
      kDeg * xml.Number(e, "sun_elevation_deg", lighting.sun_elevation_rad / kDeg, -10.0, 90.0);
  lighting.sun_intensity = xml.Number(e, "sun_intensity", lighting.sun_intensity, 0.0, 10.0);
  lighting.ambient = xml.Number(e, "ambient", lighting.ambient, 0.0, 10.0);
  lighting.sky_zenith = xml.ColourValue(e, "sky_zenith", lighting.sky_zenith);
  lighting.sky_horizon = xml.ColourValue(e, "sky_horizon", lighting.sky_horizon);
}

void ReadWind(const XmlReader& xml, const XMLElement& e, WindParams& wind) {
  xml.CheckAttributes(e, {"speed_m_s", "direction_deg", "gust_std_m_s", "vertical_gust_std_m_s",
                          "gust_length_m", "air_density_kgpm3"});
  wind.mean_speed_m_s = xml.Number(e, "speed_m_s", wind.mean_speed_m_s, 0.0, 40.0);
  wind.direction_rad = kDeg * xml.Number(e, "direction_deg", 0.0, -360.0, 360.0);
  wind.gust_std_m_s = xml.Number(e, "gust_std_m_s", wind.gust_std_m_s, 0.0, 20.0);
  wind.vertical_gust_std_m_s =
      xml.Number(e, "vertical_gust_std_m_s", 0.5 * wind.gust_std_m_s, 0.0, 20.0);
  wind.gust_length_m = xml.Number(e, "gust_length_m", wind.gust_length_m, 0.1, 10000.0);
  wind.air_density_kgpm3 = xml.Number(e, "air_density_kgpm3", wind.air_density_kgpm3, 0.5, 2.0);
}

void ReadComms(const XmlReader& xml, const XMLElement& e, CommsSpec& comms) {
  xml.CheckAttributes(e, {"latency_ms", "jitter_ms", "loss"});
  comms.latency_s = 1e-3 * xml.Number(e, "latency_ms", 1e3 * comms.latency_s, 0.0, 10000.0);
  comms.jitter_s = 1e-3 * xml.Number(e, "jitter_ms", 1e3 * comms.jitter_s, 0.0, 10000.0);
  comms.loss = xml.Number(e, "loss", comms.loss, 0.0, 1.0);
}

// Attributes a <balloon> shares with the <balloons> defaults it inherits from.
BalloonSpec ReadBalloonLook(const XmlReader& xml, const XMLElement& e, BalloonSpec spec) {
  spec.diameter_m = xml.Number(e, "diameter_m", spec.diameter_m, 0.05, 2.0);
  spec.colour = xml.ColourValue(e, "colour", spec.colour);
  spec.stiffness_Nm_per_rad =
      xml.Number(e, "stiffness_Nm_per_rad", spec.stiffness_Nm_per_rad, 0.0, 1e6);
  spec.damping_Nms_per_rad =
      xml.Number(e, "damping_Nms_per_rad", spec.damping_Nms_per_rad, 0.0, 1e6);
  spec.pop_speed_m_s = xml.Number(e, "pop_speed_m_s", spec.pop_speed_m_s, 0.0, 20.0);
  return spec;
}

void CheckBalloon(const XmlReader& xml, const XMLElement& e, const BalloonSpec& b,
                  const ArenaSpec& arena) {
  if (!arena.Contains(b.p_W_base, b.radius_m())) {
    xml.Fail(e, "balloon at (" + std::to_string(b.p_W_base.x()) + ", " +
                    std::to_string(b.p_W_base.y()) + ") lies outside the arena; expected x in [" +
                    std::to_string(b.radius_m()) + ", " +
                    std::to_string(arena.length_m - b.radius_m()) + "] and y in [" +
                    std::to_string(b.radius_m()) + ", " +
                    std::to_string(arena.width_m - b.radius_m()) + "]");
  }
  if (b.pole_length_m() < 0.3 || b.height_m >= 5.0) {
    xml.Fail(e, "balloon height_m=" + std::to_string(b.height_m) +
                    " must leave a pole of at least 0.3 m and stay below 5 m");
  }
  // The pole must stand up under gravity: stiffness above the gravity torque per radian.
  const double gravity_Nm =
      9.81 * (b.pole_mass_kg * 0.5 * b.pole_length_m() + b.balloon_mass_kg * b.height_m);
  if (b.stiffness_Nm_per_rad <= gravity_Nm) {
    xml.Fail(e, "stiffness_Nm_per_rad=" + std::to_string(b.stiffness_Nm_per_rad) +
                    " cannot hold the pole up; expected more than " + std::to_string(gravity_Nm));
  }
}

void ReadBalloons(const XmlReader& xml, const XMLElement& e, std::uint64_t seed,
                  Scenario& scenario) {
  xml.CheckAttributes(
      e, {"count", "colour", "diameter_m", "min_height_m", "max_height_m", "margin_m",
          "min_separation_m", "stiffness_Nm_per_rad", "damping_Nms_per_rad", "pop_speed_m_s"});
  xml.CheckChildren(e, {"balloon"});
  const BalloonSpec look = ReadBalloonLook(xml, e, BalloonSpec{});
  for (const XMLElement* b = e.FirstChildElement("balloon"); b != nullptr;
       b = b->NextSiblingElement("balloon")) {
    xml.CheckAttributes(*b, {"x_m", "y_m", "height_m", "colour", "diameter_m",
                             "stiffness_Nm_per_rad", "damping_Nms_per_rad", "pop_speed_m_s"});
    BalloonSpec spec = ReadBalloonLook(xml, *b, look);
    spec.id = static_cast<int>(scenario.balloons.size());
    spec.p_W_base = {xml.Number(*b, "x_m", 0.0, -kBig, kBig),
                     xml.Number(*b, "y_m", 0.0, -kBig, kBig)};
    spec.height_m = xml.Number(*b, "height_m", spec.height_m, -kBig, kBig);
    CheckBalloon(xml, *b, spec, scenario.arena);
    scenario.balloons.push_back(spec);
  }
  RandomBalloons random;
  random.count = xml.Integer(e, "count", 0, 0, 1000);
  random.look = look;
  random.min_height_m = xml.Number(e, "min_height_m", 2.0, 0.5, 4.99);
  random.max_height_m = xml.Number(e, "max_height_m", 4.0, random.min_height_m, 4.99);
  random.margin_m = xml.Number(e, "margin_m", 8.0, 0.0, kBig);
  random.min_separation_m = xml.Number(e, "min_separation_m", 6.0, 0.0, kBig);
  // Random balloons share the defaults' look: check it once, on the lowest pole.
  BalloonSpec probe = look;
  probe.height_m = random.min_height_m;
  probe.p_W_base = {0.5 * scenario.arena.length_m, 0.5 * scenario.arena.width_m};
  if (random.count > 0) CheckBalloon(xml, e, probe, scenario.arena);
  if (!PlaceRandomBalloons(random, scenario.arena, seed, scenario.balloons)) {
    xml.Fail(e, "cannot place " + std::to_string(random.count) + " balloons " +
                    std::to_string(random.min_separation_m) + " m apart in the arena with " +
                    std::to_string(random.margin_m) + " m margin; expected fewer or closer");
  }
}

// "A..B" (inclusive) or "3,5,9": the seeds a scenario test flies.
std::vector<std::uint64_t> ReadSeedSet(const XmlReader& xml, const XMLElement& element) {
  const std::string text = xml.Text(element, "seeds", "");
  const auto bad = [&] {
    xml.Fail(element, "seeds=\"" + text +
                          "\" is not a seed set; expected \"A..B\" (A <= B, at "
                          "most 10000 seeds) or a comma-separated list such as \"3,5,9\"");
  };
  const auto whole = [&](std::string_view part) {
    std::uint64_t value = 0;
    while (!part.empty() && part.front() == ' ')
      part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ')
      part.remove_suffix(1);
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || error != std::errc() || end != part.data() + part.size()) bad();
    return value;
  };
  std::vector<std::uint64_t> seeds;
  if (const std::size_t dots = text.find(".."); dots != std::string::npos) {
    const std::uint64_t first = whole(std::string_view(text).substr(0, dots));
    const std::uint64_t last = whole(std::string_view(text).substr(dots + 2));
    if (last < first || last - first >= 10000) bad();
    for (std::uint64_t seed = first; seed <= last; ++seed)
      seeds.push_back(seed);
  } else {
    std::string_view rest(text);
    while (true) {
      const std::size_t comma = rest.find(',');
      seeds.push_back(whole(rest.substr(0, comma)));
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
  }
  std::sort(seeds.begin(), seeds.end());
  if (std::adjacent_find(seeds.begin(), seeds.end()) != seeds.end()) bad();
  return seeds;
}

void ReadExpectation(const XmlReader& xml, const XMLElement& element, Scenario& scenario) {
  xml.CheckAttributes(
      element, {"seeds", "min_success_rate", "result", "balloons_popped_min", "all_popped_by_s",
                "min_attempts", "max_attempts", "min_spike_misses", "max_false_approaches",
                "max_distractor_approaches", "max_geofence_violations", "max_crashes",
                "max_mission_time_s", "min_separation_m", "max_claim_conflicts", "min_handovers"});
  ExpectationSpec expect;
  expect.line = element.GetLineNum();
  const auto given = [&](const char* name) { return element.Attribute(name) != nullptr; };
  if (given("seeds")) expect.seeds = ReadSeedSet(xml, element);
  if (given("min_success_rate")) {
    if (expect.seeds.size() < 5) {
      xml.Fail(element,
               "min_success_rate needs seeds=\"A..B\" with at least five seeds: a rate "
               "over fewer says little");
    }
    expect.min_success_rate = xml.FixedNumber(element, "min_success_rate", 1.0, 0.01, 1.0);
  }
  if (given("result")) {
    expect.result = xml.Choice(element, "result", "success",
                               {"success", "timeout", "crash", "tree_failure", "incomplete"});
  }
  const auto count = [&](const char* name, std::optional<int>& out) {
    if (given(name)) out = xml.Integer(element, name, 0, 0, 1000000);
  };
  const auto seconds = [&](const char* name, std::optional<double>& out) {
    if (given(name)) out = xml.FixedNumber(element, name, 0.0, 0.0, 1e7);
  };
  count("balloons_popped_min", expect.balloons_popped_min);
  seconds("all_popped_by_s", expect.all_popped_by_s);
  count("min_attempts", expect.min_attempts);
  count("max_attempts", expect.max_attempts);
  count("min_spike_misses", expect.min_spike_misses);
  count("max_false_approaches", expect.max_false_approaches);
  count("max_distractor_approaches", expect.max_distractor_approaches);
  count("max_geofence_violations", expect.max_geofence_violations);
  count("max_crashes", expect.max_crashes);
  seconds("max_mission_time_s", expect.max_mission_time_s);
  if (given("min_separation_m")) {
    expect.min_separation_m = xml.FixedNumber(element, "min_separation_m", 0.0, 0.0, 1000.0);
  }
  count("max_claim_conflicts", expect.max_claim_conflicts);
  count("min_handovers", expect.min_handovers);
  if ((expect.min_separation_m || expect.max_claim_conflicts || expect.min_handovers) &&
      scenario.uavs.size() < 2) {
    xml.Fail(element,
             "min_separation_m, max_claim_conflicts and min_handovers need a team: the "
             "scenario has one UAV");
  }
  if (expect.balloons_popped_min &&
      *expect.balloons_popped_min > static_cast<int>(scenario.balloons.size())) {
    xml.Fail(element, "balloons_popped_min is " + std::to_string(*expect.balloons_popped_min) +
                          " but the scenario has " + std::to_string(scenario.balloons.size()) +
                          " balloons");
  }
  scenario.expectations.push_back(expect);
}

}  // namespace

Scenario ParseScenario(std::string_view text, const std::string& source_name,
                       std::optional<std::uint64_t> seed) {
  tinyxml2::XMLDocument document;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw ScenarioError(source_name, document.ErrorLineNum(),
                        std::string("not well-formed XML: ") + document.ErrorStr());
  }
  const XMLElement* root = document.RootElement();
  XmlReader xml(source_name);
  if (root == nullptr || std::string_view(root->Name()) != "scenario") {
    throw ScenarioError(source_name, root ? root->GetLineNum() : 1,
                        "expected the root element <scenario>");
  }
  xml.CheckAttributes(*root, {"name", "seed", "step_ms", "time_limit_s"});
  xml.CheckChildren(*root, {"arena", "lighting", "wind", "balloons", "uav", "distractor", "faults",
                            "comms", "expect"});
  Scenario scenario;
  scenario.source_path = source_name;
  scenario.name = xml.Text(*root, "name", "unnamed");
  scenario.seed = static_cast<std::uint64_t>(xml.Number(*root, "seed", 1, 0, 9.0e15));
  if (seed) scenario.seed = *seed;
  scenario.step_s = 1e-3 * xml.Number(*root, "step_ms", 2.0, 1.0, 4.0);
  scenario.time_limit_s = xml.Number(*root, "time_limit_s", 900.0, 0.001, 1e7);
  // Distributions draw from a stream of their own, so adding one leaves the balloons'
  // placement and every noise source of the run unchanged.
  std::mt19937_64 draws = MakeNoiseSource(scenario.seed, "scenario/draws");
  xml.SetDraws(&draws, &scenario.drawn);
  if (const XMLElement* e = root->FirstChildElement("arena")) ReadArena(xml, *e, scenario.arena);
  if (const XMLElement* e = root->FirstChildElement("lighting"))
    ReadLighting(xml, *e, scenario.lighting);
  if (const XMLElement* e = root->FirstChildElement("wind")) ReadWind(xml, *e, scenario.wind);
  for (const XMLElement* e = root->FirstChildElement("balloons"); e != nullptr;
       e = e->NextSiblingElement("balloons")) {
    ReadBalloons(xml, *e, scenario.seed, scenario);
  }
  detail::ReadUavs(xml, *root, scenario);
  for (const XMLElement* e = root->FirstChildElement("distractor"); e != nullptr;
       e = e->NextSiblingElement("distractor")) {
    detail::ReadDistractor(xml, *e, scenario);
  }
  if (const XMLElement* e = root->FirstChildElement("faults"))
    detail::ReadFaults(xml, *e, scenario);
  if (const XMLElement* e = root->FirstChildElement("comms")) ReadComms(xml, *e, scenario.comms);
  for (const XMLElement* e = root->FirstChildElement("expect"); e != nullptr;
       e = e->NextSiblingElement("expect")) {
    ReadExpectation(xml, *e, scenario);
  }
  return scenario;
}

Scenario LoadScenario(const std::string& path, std::optional<std::uint64_t> seed) {
  std::ifstream file(path);
  if (!file) throw ScenarioError(path, 0, "cannot open the scenario file");
  std::stringstream text;
  text << file.rdbuf();
  return ParseScenario(text.str(), path, seed);
}

}  // namespace talon::sim
