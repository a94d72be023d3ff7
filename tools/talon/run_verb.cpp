#include "tools/talon/run_verb.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "tools/mission/detector_choice.hpp"
#include "tools/mission/mission_config.hpp"
#include "tools/mission/mission_run.hpp"
#include "tools/talon/verb_failed.hpp"

namespace talon::tools {
namespace {

void Run(const MissionRunRequest& options) {
  MissionRunRequest request = options;
  if (isatty(fileno(stderr))) {
    request.on_progress = [](double time_s, int popped, int total) {
      std::fprintf(stderr, "\r  t = %6.1f s   popped %d/%d ", time_s, popped, total);
      std::fflush(stderr);
    };
  }
  MissionSummary summary;
  try {
    summary = RunMission(request);
  } catch (const MissionSetupError& error) {
    std::cerr << "talon run: " << error.what() << "\n";
    throw VerbFailed(2);
  }
  if (request.on_progress) std::fprintf(stderr, "\n");
  std::cout << summary.OneLine() << "\n";
  if (!request.trace_path.empty()) std::cout << "trace: " << request.trace_path << "\n";
  if (!summary.kept_frames.is_null()) {
    const nlohmann::json& frames = summary.kept_frames;
    std::printf("frames: %d kept in %s (%.1f MB)", frames["kept"].get<int>(),
                frames["file"].get<std::string>().c_str(), frames["bytes"].get<double>() / 1e6);
    if (frames["capped_at_s"].get<double>() >= 0.0) {
      std::printf("; stopped at t=%.1f s: --frames-max-mb reached",
                  frames["capped_at_s"].get<double>());
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  if (!request.summary_path.empty()) std::cout << "summary: " << request.summary_path << "\n";
  if (summary.result != "success") throw VerbFailed(1);
}

}  // namespace

void AddRunVerb(CLI::App& app) {
  auto options = std::make_shared<MissionRunRequest>();
  CLI::App* verb = app.add_subcommand("run", "Fly a mission tree in the simulator");
  verb->add_option("--tree", options->tree_path, "mission tree XML")
      ->required()
      ->check(CLI::ExistingFile);
  verb->add_option("--scenario", options->scenario_path, "scenario XML (sim/SCENARIO_FORMAT.md)")
      ->required()
      ->check(CLI::ExistingFile);
  verb->add_option("--seed", options->seed, "seed (default: the scenario's)");
  verb->add_option("--trace", options->trace_path, "write the tick and world trace (JSON lines)");
  verb->add_option("--summary", options->summary_path, "write the mission summary (JSON)");
  verb->add_option("--video", options->video_path, "write the forward camera's video (MP4)");
  options->frames.base_hz = 2.0;
  verb->add_option("--frames-hz", options->frames.base_hz,
                   "with --trace: forward-camera frames kept per second, with what perception "
                   "made of them, beside the trace in TRACE.frames.bin (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 30.0));
  verb->add_option("--frames-engaged-hz", options->frames.engaged_hz,
                   "frames kept per second from 2 s before to 2 s after each approach")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 30.0));
  auto frames_max_mb = std::make_shared<double>(25.0);
  verb->add_option("--frames-max-mb", *frames_max_mb,
                   "stop keeping frames once the sidecar reaches this size, MB")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 10000.0));
  verb->add_flag("--realtime", options->realtime, "pace the simulation to the wall clock");
  auto mission_path = std::make_shared<std::string>();
  auto colours = std::make_shared<std::vector<std::string>>();
  auto detector = std::make_shared<std::string>("colour");
  verb->add_option("--mission", *mission_path,
                   "mission configuration JSON: balloon colours and count (trees/missions/; "
                   "default: five green balloons, as MBZIRC 2020)")
      ->check(CLI::ExistingFile);
  verb->add_option("--balloon-colour", *colours,
                   "colour classes to look for (red, green, white); overrides --mission's");
  verb->add_option("--detector", *detector,
                   "balloon detector: colour, or dnn:MODEL.onnx (tools/training/; its boxes "
                   "are ranged from their size and fused with depth)")
      ->capture_default_str();
  verb->callback([options, mission_path, colours, detector, frames_max_mb] {
    options->frames_max_bytes = static_cast<std::int64_t>(*frames_max_mb * 1e6);
    try {
      if (!mission_path->empty()) options->mission = LoadMissionConfig(*mission_path);
      if (!colours->empty()) {
        options->mission.balloon_colours = *colours;
        ParseMissionConfig(nlohmann::json({{"balloon_colours", *colours}}).dump(),
                           "--balloon-colour");
      }
      ParseDetectorChoice(*detector).ApplyTo(options->mission.runtime.perception);
    } catch (const std::invalid_argument& error) {
      std::cerr << "talon run: " << error.what() << "\n";
      throw VerbFailed(2);
    }
    Run(*options);
  });
}

}  // namespace talon::tools
