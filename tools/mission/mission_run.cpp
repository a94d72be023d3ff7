#include "tools/mission/mission_run.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <opencv2/core/utility.hpp>
#include <thread>

#include "bt/core/errors.hpp"
#include "bt/core/node_status.hpp"
#include "bt/trace/trace_writer.hpp"
#include "bt/xml/tree_loader.hpp"
#include "perception/detection/colour_and_shape_detector.hpp"
#include "sim/scenario_error.hpp"
#include "sim/scenario_loader.hpp"
#include "tools/frames/frames_error.hpp"
#include "tools/mission/mission_scorer.hpp"
#include "tools/mission/mission_setup_from_scenario.hpp"
#include "tools/mission/node_catalogue.hpp"
#include "tools/mission/overlaid_video.hpp"
#include "tools/mission/perception_config.hpp"
#include "tools/mission/runtime_config.hpp"
#include "tools/mission/sim_platform.hpp"
#include "tools/mission/sim_team.hpp"
#include "tools/mission/world_model_config.hpp"
#include "tools/mission/world_record.hpp"

namespace talon::tools {
namespace {

/// The task manager speaks five times a second, as the UAVs report.
constexpr double kTaskManagerPeriod_s = 0.2;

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

namespace {

/// What the scenario drew from its distributions for this seed, for the trace and summary.
nlohmann::json DrawsJson(const sim::Scenario& scenario) {
  nlohmann::json draws = nlohmann::json::array();
  for (const sim::DrawnValue& draw : scenario.drawn) {
    draws.push_back({{"element", draw.element},
                     {"attribute", draw.attribute},
                     {"given", draw.given},
                     {"value", draw.value}});
  }
  return draws;
}

nlohmann::json MissionJson(const MissionConfig& mission) {
  return {{"balloon_colours", mission.balloon_colours},
          {"balloon_count", mission.balloon_count},
          {"world_model", WorldModelParamsJson(mission.world_model)},
          {"runtime", RuntimeParamsJson(mission.runtime)},
          {"pole_clearance", PoleClearanceParamsJson(mission.runtime)},
          {"team", TeamParamsJson(mission.runtime)},
          {"separation", SeparationParamsJson(mission.runtime)},
          {"task_manager", TaskManagerParamsJson(mission.runtime)},
          {"perception", PerceptionParamsJson(mission.runtime.perception)},
          {"file", mission.source_path}};
}

std::string ResultOf(const MissionSummary& summary, bool tree_failed, bool all_finished) {
  if (summary.crashes > 0) return "crash";
  if (tree_failed) return "tree_failure";
  if (summary.balloons_popped == summary.balloons_total) return "success";
  return all_finished ? "incomplete" : "timeout";
}

}  // namespace

MissionSummary RunMission(const MissionRunRequest& request, const sim::Scenario& scenario) {
  const int uav_count = static_cast<int>(scenario.uavs.size());
  if (uav_count < 1) throw MissionSetupError("the scenario has no UAV to fly");
  const bool team = uav_count > 1;
  // A mission is one thread's work: OpenCV's workers cost more in hand-offs than they save on
  // images this small, and would compete with a campaign's other workers and parallel tests.
  cv::setNumThreads(1);
  const bt::NodeFactory factory = MakeNodeFactory();
  // One tree per UAV, each with its own blackboard, as each would run on its own computer.
  std::vector<bt::Tree> trees;
  for (int k = 0; k < uav_count; ++k)
    trees.push_back(LoadMissionTree(factory, request.tree_path));
  const auto trace_out = OpenOutput(request.trace_path, "trace");
  const auto summary_out = OpenOutput(request.summary_path, "summary");

  nodes::MissionParams params = request.mission.runtime;
  params.world_model = request.mission.world_model;
  const std::vector<std::string>& colours = request.mission.balloon_colours;
  try {
    params.perception.detector.colours =
        perception::ColourAndShapeDetectorParams::ForColours(colours).colours;
  } catch (const std::invalid_argument& error) {
    throw MissionSetupError(std::string("balloon colour: ") + error.what());
  }
  std::vector<nodes::MissionSetup> setups;
  for (int k = 0; k < uav_count; ++k)
    setups.push_back(MissionSetupFor(scenario, k, request.mission.balloon_count));

  const auto wall_start = std::chrono::steady_clock::now();
  sim::World world(scenario);
  std::vector<std::unique_ptr<SimPlatform>> platforms;
  for (int k = 0; k < uav_count; ++k)
    platforms.push_back(std::make_unique<SimPlatform>(world, k));
  std::vector<std::string> class_names;
  for (const perception::ColourClassSpec& colour : params.perception.detector.colours)
    class_names.push_back(colour.name);
  std::optional<OverlaidVideo> video;
  if (!request.video_path.empty()) {
    const perception::CameraIntrinsics& camera = platforms[0]->description().forward_camera;
    video.emplace(request.video_path, scenario.uavs[0].cameras[0].rate_hz, camera.width_px,
                  camera.height_px, class_names);
  }
  std::optional<frames::FrameSidecarWriter> sidecar;
  std::vector<std::unique_ptr<FrameKeeper>> keepers;
  if (trace_out && request.frames.base_hz > 0.0) {
    try {
      sidecar.emplace(frames::SidecarPathFor(request.trace_path), request.frames_max_bytes);
    } catch (const frames::FramesError& error) {
      throw MissionSetupError(error.what());
    }
    FrameKeeperParams frame_params = request.frames;
    frame_params.depth_pairing_s = params.depth_pairing_s;
    for (int k = 0; k < uav_count; ++k) {
      keepers.push_back(std::make_unique<FrameKeeper>(k, frame_params, class_names, *sidecar));
      platforms[k]->OnDepthImage([keeper = keepers.back().get()](const nodes::DepthImage& depth) {
        keeper->OnDepth(depth);
      });
    }
  }
  for (int k = 0; k < uav_count; ++k) {
    FrameKeeper* keeper = keepers.empty() ? nullptr : keepers[k].get();
    OverlaidVideo* video_out = k == 0 && video ? &*video : nullptr;
    if (keeper == nullptr && video_out == nullptr) continue;
    platforms[k]->OnImage([keeper, video_out](const nodes::CameraImage& image) {
      if (video_out != nullptr) video_out->OnImage(image);
      if (keeper != nullptr) keeper->OnImage(image);
    });
  }

  std::optional<TeamBus> bus;
  std::optional<SimTaskManager> task_manager;
  std::vector<std::unique_ptr<SimTeamLink>> links;
  if (team) {
    // The radio draws its losses from a stream of its own, so the UAVs' noise is unchanged.
    bus.emplace(uav_count + 1, scenario.comms, scenario.seed ^ 0x7465616d72616469ULL);
    task_manager.emplace(*bus, TaskManagerFor(scenario, setups[0], params.task_manager),
                         kTaskManagerPeriod_s);
    for (int k = 0; k < uav_count; ++k)
      links.push_back(std::make_unique<SimTeamLink>(*bus, world, k));
  }
  std::vector<std::unique_ptr<nodes::MissionRuntime>> runtimes;
  std::vector<const nodes::MissionRuntime*> runtime_views;
  for (int k = 0; k < uav_count; ++k) {
    std::optional<nodes::TeamMembership> membership;
    if (team) {
      const control::ConvexPolygon& search_area = task_manager->manager().search_area();
      membership = nodes::TeamMembership{k,
                                         links[k].get(),
                                         {task_manager->manager().initial_cells()[k], search_area,
                                          task_manager->manager().initial_cells()}};
    }
    runtimes.push_back(std::make_unique<nodes::MissionRuntime>(*platforms[k], trees[k], setups[k],
                                                               params, membership));
    runtime_views.push_back(runtimes.back().get());
  }
  MissionScorer scorer(scenario, nodes::MissionRuntime::FenceFor(setups[0], params));

  std::vector<std::unique_ptr<bt::TraceWriter>> traces;
  if (trace_out) {
    nlohmann::json polygon = nlohmann::json::array();
    for (const Eigen::Vector2d& corner : setups[0].arena.corners_W()) {
      polygon.push_back({corner.x(), corner.y()});
    }
    for (int k = 0; k < uav_count; ++k) {
      nlohmann::json run = {{"scenario", scenario.name},
                            {"scenario_file", scenario.source_path},
                            {"seed", scenario.seed},
                            {"scenario_draws", DrawsJson(scenario)},
                            {"mission", MissionJson(request.mission)},
                            {"uav", k},
                            {"arena", {{"polygon", polygon}}}};
      if (sidecar) {
        // By name alone: the sidecar is found beside the trace, wherever the two are moved.
        run["frames"] = {
            {"file", std::filesystem::path(sidecar->path()).filename().string()},
            {"format", "talon-frames"},
            {"version", 1},
            {"base_hz", request.frames.base_hz},
            {"engaged_hz", request.frames.engaged_hz},
            {"max_bytes", request.frames_max_bytes},
            // For the viewer's map: the wedge the camera looks into.
            {"hfov_rad", platforms[k]->description().forward_camera.HorizontalFov_rad()}};
      }
      nlohmann::json stamp = team ? nlohmann::json{{"uav", k}} : nlohmann::json::object();
      traces.push_back(std::make_unique<bt::TraceWriter>(*trace_out, trees[k], run, stamp));
    }
  }
  // The UAVs whose missions count: a UAV the scenario fails drops out of the team's end.
  const auto all_finished = [&] {
    for (int k = 0; k < uav_count; ++k) {
      if (!runtimes[k]->finished() && !scorer.failed(k)) return false;
    }
    return true;
  };
  double next_snapshot_s = 0.0;
  double next_progress_s = 0.0;
  std::size_t events_traced = 0;
  for (;;) {
    for (int k = 0; k < uav_count; ++k) {
      runtimes[k]->Update();
      scorer.ScoreApproaches(world, k, runtimes[k]->context().approaches());
      if (k == 0 && video) video->AfterUpdate(*runtimes[0], 0);
      if (keepers.empty()) continue;
      for (const nlohmann::json& record : keepers[k]->AfterUpdate(*runtimes[k])) {
        traces[0]->WriteRecord(record);
      }
    }
    if (team) {
      task_manager->Update(world.time_s());
      scorer.ScoreClaims(world, runtime_views);
    }
    const double t_s = world.time_s();
    if (!traces.empty() && t_s + 1e-9 >= next_snapshot_s) {
      traces[0]->WriteRecord(WorldRecord(world, runtime_views));
      next_snapshot_s += request.snapshot_period_s;
    }
    for (; events_traced < world.events().size(); ++events_traced) {
      if (!traces.empty()) traces[0]->WriteRecord(EventRecord(world.events()[events_traced]));
    }
    if (request.on_progress && t_s >= next_progress_s) {
      request.on_progress(t_s, scorer.balloons_popped(world), scenario.balloons.size());
      next_progress_s += 1.0;
    }
    if (all_finished() || world.TimeLimitReached() || scorer.crashed(world)) break;
    if (request.realtime) {
      std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(t_s));
    }
    world.Step();
    scorer.Observe(world);
  }
  if (!traces.empty()) traces[0]->WriteRecord(WorldRecord(world, runtime_views));

  MissionSummary summary = scorer.Summarise(world);
  summary.tree = request.tree_path;
  summary.scenario_draws = DrawsJson(scenario);
  summary.mission = MissionJson(request.mission);
  bool tree_failed = false;
  for (int k = 0; k < uav_count; ++k) {
    const nodes::MissionRuntime& runtime = *runtimes[k];
    UavSummary& uav = summary.uavs[k];
    uav.tree_status = std::string(bt::ToString(runtime.status()));
    uav.geofence_interventions = runtime.counters().geofence_interventions;
    uav.separation_interventions = runtime.counters().separation_interventions;
    summary.geofence_interventions += uav.geofence_interventions;
    summary.ticks += runtime.counters().ticks;
    summary.frames += runtime.counters().frames;
    summary.depth_fused += runtime.counters().depth_fused;
    if (uav.failed) continue;
    const int believed = runtime.context().world_model().PoppedCount();
    summary.balloons_believed_popped = std::max(summary.balloons_believed_popped, believed);
    if (runtime.status() == bt::NodeStatus::kFailure && !tree_failed) {
      tree_failed = true;
      summary.tree_status = uav.tree_status;
    }
  }
  if (!tree_failed) summary.tree_status = summary.uavs[0].tree_status;
  for (int k = 0; k < uav_count; ++k) {
    if (const std::optional<bt::TickError>& error = trees[k].last_error()) {
      summary.failed_node = (team ? scenario.uavs[k].name + ": " : "") + error->path;
      summary.failure_message = error->message;
      break;
    }
  }
  if (team) {
    const control::TaskManager::Counters& counters = task_manager->manager().counters();
    summary.handovers = counters.handovers;
    summary.helps = counters.helps;
    summary.claims_granted = counters.claims_granted;
    summary.claims_refused = counters.claims_refused;
    summary.messages_sent = bus->sent();
    summary.messages_lost = bus->lost();
  }
  if (sidecar) {
    int kept = 0;
    double capped_at_s = -1.0;
    for (const std::unique_ptr<FrameKeeper>& keeper : keepers) {
      kept += keeper->kept();
      if (keeper->capped_at_s() >= 0.0 &&
          (capped_at_s < 0.0 || keeper->capped_at_s() < capped_at_s))
        capped_at_s = keeper->capped_at_s();
    }
    summary.kept_frames = {{"file", sidecar->path()},
                           {"kept", kept},
                           {"bytes", sidecar->bytes_written()},
                           {"capped_at_s", capped_at_s}};
  }
  summary.result = ResultOf(summary, tree_failed, all_finished());
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.real_time_factor =
      summary.wall_time_s > 0.0 ? summary.mission_time_s / summary.wall_time_s : 0.0;
  if (summary_out) *summary_out << summary.ToJson().dump(2) << '\n';
  return summary;
}

}  // namespace talon::tools
