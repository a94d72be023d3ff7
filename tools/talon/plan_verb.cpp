#include "tools/talon/plan_verb.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/frames/angles.hpp"
#include "control/geometry/convex_polygon.hpp"
#include "control/search/plan_svg.hpp"
#include "control/search/search_plan.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_loader.hpp"
#include "tools/mission/mission_setup_from_scenario.hpp"
#include "tools/talon/verb_failed.hpp"

namespace talon::tools {
namespace {

using control::ConvexPolygon;
using control::SearchPlan;

// What the user typed, in the units they typed it (degrees at this edge only).
struct PlanOptions {
  std::vector<double> arena_box_m{100.0, 40.0};
  std::vector<std::string> arena_polygon;
  double margin_m = 5.0;
  double clearance_m = 2.0;
  double altitude_m = 4.0;
  double z_min_m = 0.5;
  double z_max_m = 20.0;
  double speed_m_s = 2.0;
  double accel_m_s2 = 1.0;
  std::string resolution = "640x480";
  double hfov_deg = 90.0;
  double detection_range_m = 10.0;
  double min_target_px = 8.0;
  double overlap = 0.1;
  std::optional<double> lane_direction_deg;
  std::vector<double> start_m;
  std::string svg_path;
  std::string scenario_path;
  std::optional<std::uint64_t> seed;
};

// Which scenario figures the command line overrides (given explicitly, CLI11 count() > 0).
struct PlanOverrides {
  bool arena = false;
  bool z_max = false;
  bool resolution = false;
  bool hfov = false;
};

Eigen::Vector2d ParsePoint(const std::string& text) {
  std::istringstream in(text);
  double x = 0.0;
  double y = 0.0;
  char comma = 0;
  if (!(in >> x >> comma >> y) || comma != ',' || !(in >> std::ws).eof()) {
    throw std::invalid_argument("--arena-polygon: corner '" + text + "' is not X,Y (metres)");
  }
  return {x, y};
}

void ParseResolution(const std::string& text, control::SearchCamera& camera) {
  std::istringstream in(text);
  int width = 0;
  int height = 0;
  char x = 0;
  if (!(in >> width >> x >> height) || (x != 'x' && x != 'X') || !(in >> std::ws).eof()) {
    throw std::invalid_argument("--resolution: '" + text + "' is not WIDTHxHEIGHT, e.g. 640x480");
  }
  camera.width_px = width;
  camera.height_px = height;
}

SearchPlan::Request MakeRequest(const PlanOptions& o) {
  SearchPlan::Request request;
  if (!o.arena_polygon.empty()) {
    std::vector<Eigen::Vector2d> corners;
    for (const std::string& corner : o.arena_polygon)
      corners.push_back(ParsePoint(corner));
    request.arena = ConvexPolygon(corners);
  } else {
    request.arena = ConvexPolygon::Box({0.0, 0.0}, {o.arena_box_m[0], o.arena_box_m[1]});
  }
  request.margin_m = o.margin_m;
  request.clearance_m = o.clearance_m;
  request.altitude_m = o.altitude_m;
  request.z_min_m = o.z_min_m;
  request.z_max_m = o.z_max_m;
  request.follower.speed_max_m_s = o.speed_m_s;
  request.follower.accel_max_m_s2 = o.accel_m_s2;
  ParseResolution(o.resolution, request.camera);
  request.camera.hfov_rad = control::DegToRad(o.hfov_deg);
  request.camera.detection_range_m = o.detection_range_m;
  request.camera.min_target_px = o.min_target_px;
  request.camera.overlap_fraction = o.overlap;
  if (o.lane_direction_deg) request.lane_direction_rad = control::DegToRad(*o.lane_direction_deg);
  if (!o.start_m.empty()) request.p_W_start = Eigen::Vector2d(o.start_m[0], o.start_m[1]);
  return request;
}

// The forward camera of the scenario's first UAV: the one the search plans for.
const sim::CameraSpec& ForwardCamera(const sim::Scenario& scenario) {
  const sim::UavSpec& uav = scenario.uavs.front();
  for (const sim::CameraSpec& camera : uav.cameras) {
    if (camera.name == "forward") return camera;
  }
  std::string names;
  for (const sim::CameraSpec& camera : uav.cameras)
    names += (names.empty() ? "'" : ", '") + camera.name + "'";
  throw std::invalid_argument("--scenario: " + scenario.source_path + ": UAV '" + uav.name +
                              "' has no camera named 'forward' (it has " + names +
                              "); expected the search camera to be named 'forward'");
}

// Replaces the defaults in `request` with the scenario's arena box, fence ceiling and
// forward camera, except where the command line gave a value explicitly.
void ApplyScenario(const sim::Scenario& scenario, const PlanOverrides& overrides,
                   SearchPlan::Request& request) {
  const sim::ArenaSpec& arena = scenario.arena;
  if (!overrides.arena) {
    request.arena = ConvexPolygon::Box({0.0, 0.0}, {arena.length_m, arena.width_m});
  }
  if (!overrides.z_max) request.z_max_m = arena.height_m;
  const sim::CameraSpec& camera = ForwardCamera(scenario);
  if (!overrides.resolution) {
    request.camera.width_px = camera.width_px;
    request.camera.height_px = camera.height_px;
  }
  if (!overrides.hfov) request.camera.hfov_rad = camera.hfov_rad;
}

void PrintScenario(const sim::Scenario& scenario) {
  const sim::ArenaSpec& arena = scenario.arena;
  std::printf(
      "scenario          %s from %s, seed %llu: arena %.1f x %.1f x %.1f m, %s forward camera\n",
      scenario.name.c_str(), scenario.source_path.c_str(),
      static_cast<unsigned long long>(scenario.seed), arena.length_m, arena.width_m, arena.height_m,
      scenario.uavs.front().name.c_str());
}

void PrintPlan(const SearchPlan::Request& request, const SearchPlan& plan) {
  const Eigen::Vector2d ex = plan.search_area.ExtentAlong(Eigen::Vector2d::UnitX());
  const Eigen::Vector2d ey = plan.search_area.ExtentAlong(Eigen::Vector2d::UnitY());
  const control::SearchCamera& camera = request.camera;
  std::printf("search area       %.1f m x %.1f m bounds, %.1f m^2 (arena less %.1f m)\n",
              ex[1] - ex[0], ey[1] - ey[0], plan.search_area.Area_m2(), request.margin_m);
  std::printf("camera            %dx%d px, hfov %.1f deg, range %.1f m, swath %.2f m\n",
              camera.width_px, camera.height_px, control::RadToDeg(camera.hfov_rad),
              camera.EffectiveRange_m(), plan.swath_width_m);
  std::printf("lane spacing      %.2f m, %d lanes (camera allows %.2f m)\n", plan.lane_spacing_m,
              plan.lane_count, camera.LaneSpacing_m());
  std::printf(
      "seen ahead        %.1f m of a lane once %.1f m of it is flown: not flown again after an "
      "interception\n",
      plan.seen_ahead_m, plan.seen_from_m);
  std::printf("path length       %.1f m at %.1f m altitude\n", plan.path_length_m,
              request.altitude_m);
  std::printf("expected time     %.1f s at %.1f m/s, %.1f m/s^2, stopping at each turn\n",
              plan.expected_time_s, request.follower.speed_max_m_s,
              request.follower.accel_max_m_s2);
  std::printf("covered fraction  %.1f %% of the search area, %.1f %% of the arena\n",
              100.0 * plan.covered_fraction_search, 100.0 * plan.covered_fraction_arena);
}

// The team's plans: the task manager's first partition of the search area (as `talon run`
// flies it), each UAV's cell swept from its take-off spot. Prints a line per UAV.
std::vector<SearchPlan> PlanTeam(const sim::Scenario& scenario, const SearchPlan::Request& whole) {
  // The plan needs no balloons: the count only decides when a flown mission may go home.
  nodes::MissionSetup setup = tools::MissionSetupFor(scenario, 0, /*balloons_expected=*/0);
  setup.arena = whole.arena;
  setup.search_margin_m = whole.margin_m;
  const control::TaskManager manager = tools::TaskManagerFor(scenario, setup);
  std::vector<SearchPlan> plans;
  std::printf(
      "team              %zu UAVs, the search area split into Voronoi cells along the "
      "lanes\n",
      scenario.uavs.size());
  for (std::size_t k = 0; k < scenario.uavs.size(); ++k) {
    SearchPlan::Request request = whole;
    request.arena = manager.initial_cells()[k];
    request.margin_m = 0.0;
    request.clearance_m = 0.0;
    request.p_W_start = scenario.uavs[k].p_WB.head<2>();
    plans.push_back(SearchPlan::Make(request));
    const SearchPlan& plan = plans.back();
    const Eigen::Vector2d centre = plan.search_area.Centroid_W();
    std::printf("  %-15s cell %.0f m^2 around (%.1f, %.1f), %d lanes, path %.1f m, %.1f s\n",
                scenario.uavs[k].name.c_str(), plan.search_area.Area_m2(), centre.x(), centre.y(),
                plan.lane_count, plan.path_length_m, plan.expected_time_s);
  }
  return plans;
}

void RunPlan(const PlanOptions& options, const PlanOverrides& overrides) {
  // A bad scenario file throws sim::ScenarioError ("file:line: ..."); main reports it and
  // exits non-zero.
  std::optional<sim::Scenario> scenario;
  if (!options.scenario_path.empty()) {
    scenario = sim::LoadScenario(options.scenario_path, options.seed);
  }
  try {
    SearchPlan::Request request = MakeRequest(options);
    if (scenario) ApplyScenario(*scenario, overrides, request);
    const SearchPlan plan = SearchPlan::Make(request);
    // Open the SVG before printing, so a bad path fails before any output.
    std::ofstream svg;
    if (!options.svg_path.empty()) {
      svg.open(options.svg_path);
      if (!svg) throw std::invalid_argument("--svg: cannot write '" + options.svg_path + "'");
    }
    if (scenario) PrintScenario(*scenario);
    PrintPlan(request, plan);
    if (scenario && scenario->uavs.size() > 1) {
      const std::vector<SearchPlan> team = PlanTeam(*scenario, request);
      if (svg.is_open()) svg << control::RenderTeamPlanSvg(request.arena, team);
    } else if (svg.is_open()) {
      svg << control::RenderPlanSvg(request.arena, plan);
    }
    if (svg.is_open()) {
      if (!svg.flush())
        throw std::invalid_argument("--svg: cannot write '" + options.svg_path + "'");
      std::printf("svg               %s\n", options.svg_path.c_str());
    }
  } catch (const std::invalid_argument& e) {
    // Bad input, as a bad option is: one line and exit 2.
    std::fprintf(stderr, "talon plan: %s\n", e.what());
    throw VerbFailed(2);
  }
}

}  // namespace

void AddPlanVerb(CLI::App& app) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* plan = app.add_subcommand(
      "plan",
      "Plan the lawn-mower search: path length, lane spacing, time, coverage; for a scenario "
      "with several UAVs also the partition into cells and each UAV's path");
  plan->add_option("--scenario", options->scenario_path,
                   "Scenario XML (sim/SCENARIO_FORMAT.md): arena, fence ceiling and the first "
                   "UAV's forward camera; options given explicitly override it");
  plan->add_option("--seed", options->seed,
                   "Scenario seed (default: the scenario's); places its random balloons")
      ->needs("--scenario");
  CLI::Option* arena_box = plan->add_option("--arena-box", options->arena_box_m,
                                            "Arena as a box from (0,0) to (LENGTH,WIDTH), metres")
                               ->expected(2)
                               ->delimiter(',')
                               ->capture_default_str();
  CLI::Option* arena_polygon =
      plan->add_option("--arena-polygon", options->arena_polygon,
                       "Arena as convex polygon corners X,Y ... in metres (replaces --arena-box)");
  plan->add_option("--margin", options->margin_m, "Distance kept from the nets, m")
      ->capture_default_str();
  plan->add_option("--clearance", options->clearance_m,
                   "Closest a lane end may come to the nets (slanted edges), m")
      ->capture_default_str();
  plan->add_option("--altitude", options->altitude_m, "Search altitude, m")->capture_default_str();
  plan->add_option("--z-min", options->z_min_m, "Geofence floor, m")->capture_default_str();
  CLI::Option* z_max = plan->add_option("--z-max", options->z_max_m,
                                        "Geofence ceiling, m (scenario: the arena's height)")
                           ->capture_default_str();
  plan->add_option("--speed", options->speed_m_s, "Search speed, m/s")->capture_default_str();
  plan->add_option("--accel", options->accel_m_s2, "Acceleration limit, m/s^2")
      ->capture_default_str();
  CLI::Option* resolution =
      plan->add_option("--resolution", options->resolution, "Camera resolution WIDTHxHEIGHT")
          ->capture_default_str();
  CLI::Option* hfov =
      plan->add_option("--hfov-deg", options->hfov_deg, "Camera horizontal field of view, degrees")
          ->capture_default_str();
  plan->add_option("--detection-range", options->detection_range_m,
                   "Range at which a balloon is detected, m")
      ->capture_default_str();
  plan->add_option("--min-target-px", options->min_target_px,
                   "Pixels a 0.45 m balloon must span to be detected (0: no cap)")
      ->capture_default_str();
  plan->add_option("--overlap", options->overlap, "Share of the swath flown twice, 0..1")
      ->capture_default_str();
  plan->add_option("--lane-direction-deg", options->lane_direction_deg,
                   "Lane heading, degrees counter-clockwise from east (default: longest edge)");
  plan->add_option("--start", options->start_m, "Vehicle position X,Y; the path starts nearest")
      ->expected(2)
      ->delimiter(',');
  plan->add_option("--svg", options->svg_path, "Write the path over the arena to this SVG file");
  plan->callback([=] {
    PlanOverrides overrides;
    overrides.arena = arena_box->count() > 0 || arena_polygon->count() > 0;
    overrides.z_max = z_max->count() > 0;
    overrides.resolution = resolution->count() > 0;
    overrides.hfov = hfov->count() > 0;
    RunPlan(*options, overrides);
  });
}

}  // namespace talon::tools
