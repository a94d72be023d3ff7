#include "tools/mission/mission_run.hpp"

#include <chrono>
#include <fstream>
#include <memory>
#include <opencv2/videoio.hpp>
#include <thread>

#include "bt/core/errors.hpp"
#include "bt/core/node_status.hpp"
#include "bt/trace/trace_writer.hpp"
#include "bt/xml/tree_loader.hpp"
#include "perception/detection/colour_and_shape_detector.hpp"
#include "sim/scenario_error.hpp"
#include "sim/scenario_loader.hpp"
#include "tools/mission/mission_scorer.hpp"
#include "tools/mission/mission_setup_from_scenario.hpp"
#include "tools/mission/node_catalogue.hpp"
#include "tools/mission/sim_platform.hpp"
#include "tools/mission/world_record.hpp"

namespace talon::tools {
namespace {

std::unique_ptr<std::ofstream> OpenOutput(const std::string& path, const char* what) {
  if (path.empty()) return nullptr;
  auto out = std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc);
  if (!*out) {
    throw MissionSetupError("cannot write the " + std::string(what) + " to '" + path +
                            "' (does the folder exist, is it writable?)");
  }
  return out;
}

/// The factory must outlive the tree: nodes keep pointers to its manifests' ports.
bt::Tree LoadMissionTree(const bt::NodeFactory& factory, const std::string& path) {
  try {
    return bt::TreeLoader(factory).LoadFile(path);
  } catch (const bt::LoadError& error) {
    throw MissionSetupError(std::string(error.what()) + "\n(run `talon check " + path +
                            "` for every problem of the file)");
  }
}

}  // namespace

MissionSummary RunMission(const MissionRunRequest& request) {
  sim::Scenario scenario;
  try {
    scenario = sim::LoadScenario(request.scenario_path, request.seed);
  } catch (const sim::ScenarioError& error) {
    throw MissionSetupError(error.what());
  }
  return RunMission(request, scenario);
}

MissionSummary RunMission(const MissionRunRequest& request, const sim::Scenario& scenario) {
  if (scenario.uavs.size() != 1) {
    throw MissionSetupError("this mission flies one UAV; the scenario has " +
                            std::to_string(scenario.uavs.size()));
  }
  const bt::NodeFactory factory = MakeNodeFactory();
  bt::Tree tree = LoadMissionTree(factory, request.tree_path);
  const auto trace_out = OpenOutput(request.trace_path, "trace");
  const auto summary_out = OpenOutput(request.summary_path, "summary");

  nodes::MissionParams params = request.params;
  const std::vector<std::string> colours = request.balloon_colours.empty()
                                               ? std::vector{BalloonColourPreset(scenario)}
                                               : request.balloon_colours;
  try {
    params.perception.detector = perception::ColourAndShapeDetectorParams::ForColours(colours);
  } catch (const std::invalid_argument& error) {
    throw MissionSetupError(std::string("balloon colour: ") + error.what());
  }
  const nodes::MissionSetup setup = MissionSetupFor(scenario, 0);

  const auto wall_start = std::chrono::steady_clock::now();
  sim::World world(scenario);
  SimPlatform platform(world, 0);
  cv::VideoWriter video;
  if (!request.video_path.empty()) {
    const perception::CameraIntrinsics& camera = platform.description().forward_camera;
    video.open(request.video_path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
               scenario.uavs[0].cameras[0].rate_hz, cv::Size(camera.width_px, camera.height_px));
    if (!video.isOpened()) {
      throw MissionSetupError("cannot write the video to '" + request.video_path +
                              "' (an .mp4 path in a writable folder?)");
    }
    platform.OnImage([&video](const nodes::CameraImage& image) { video.write(image.image_bgr); });
  }
  nodes::MissionRuntime runtime(platform, tree, setup, params);
  MissionScorer scorer(scenario, nodes::MissionRuntime::FenceFor(setup, params));

  std::unique_ptr<bt::TraceWriter> trace;
  if (trace_out) {
    nlohmann::json polygon = nlohmann::json::array();
    for (const Eigen::Vector2d& corner : setup.arena.corners_W()) {
      polygon.push_back({corner.x(), corner.y()});
    }
    const nlohmann::json run = {{"scenario", scenario.name},
                                {"scenario_file", scenario.source_path},
                                {"seed", scenario.seed},
                                {"uav", 0},
                                {"arena", {{"polygon", polygon}}}};
    trace = std::make_unique<bt::TraceWriter>(*trace_out, tree, run);
  }
  const std::vector<const nodes::MissionRuntime*> runtimes = {&runtime};
  double next_snapshot_s = 0.0;
  double next_progress_s = 0.0;
  std::size_t events_traced = 0;
  for (;;) {
    runtime.Update();
    scorer.ScoreApproaches(world, runtime.context().approaches());
    const double t_s = world.time_s();
    if (trace && t_s + 1e-9 >= next_snapshot_s) {
      trace->WriteRecord(WorldRecord(world, runtimes));
      next_snapshot_s += request.snapshot_period_s;
    }
    for (; events_traced < world.events().size(); ++events_traced) {
      if (trace) trace->WriteRecord(EventRecord(world.events()[events_traced]));
    }
    if (request.on_progress && t_s >= next_progress_s) {
      request.on_progress(t_s, scorer.balloons_popped(world), scenario.balloons.size());
      next_progress_s += 1.0;
    }
    if (runtime.finished() || world.TimeLimitReached() || scorer.crashed(world)) break;
    if (request.realtime) {
      std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(t_s));
    }
    world.Step();
    scorer.Observe(world);
  }
  if (trace) trace->WriteRecord(WorldRecord(world, runtimes));

  MissionSummary summary = scorer.Summarise(world, runtime.context().approaches());
  summary.tree = request.tree_path;
  summary.tree_status = std::string(bt::ToString(runtime.status()));
  if (tree.last_error()) {
    summary.failed_node = tree.last_error()->path;
    summary.failure_message = tree.last_error()->message;
  }
  for (const nodes::BelievedBalloon& belief : runtime.context().world_model().balloons()) {
    summary.balloons_believed_popped += belief.popped ? 1 : 0;
  }
  summary.geofence_interventions = runtime.counters().geofence_interventions;
  summary.ticks = runtime.counters().ticks;
  summary.frames = runtime.counters().frames;
  if (summary.crashes > 0) {
    summary.result = "crash";
  } else if (runtime.status() == bt::NodeStatus::kFailure) {
    summary.result = "tree_failure";
  } else if (summary.balloons_popped == summary.balloons_total) {
    summary.result = "success";
  } else if (runtime.finished()) {
    summary.result = "incomplete";
  } else {
    summary.result = "timeout";
  }
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.real_time_factor =
      summary.wall_time_s > 0.0 ? summary.mission_time_s / summary.wall_time_s : 0.0;
  if (summary_out) *summary_out << summary.ToJson().dump(2) << '\n';
  return summary;
}

}  // namespace talon::tools
