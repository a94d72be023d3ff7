#include "tools/talon/snapshot_verb.hpp"

#include <cstdint>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "sim/scenario_loader.hpp"
#include "sim/snapshot.hpp"
#include "tools/talon/usage_errors.hpp"

namespace talon::tools {
namespace {

struct SnapshotOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  int uav = 0;
  double time_s = 0.0;
  std::string camera = "forward";
  std::string output;
};

void RunSnapshot(const SnapshotOptions& options) {
  const sim::Scenario scenario = sim::LoadScenario(options.scenario, options.seed);
  const sim::CameraFrame frame =
      sim::TakeSnapshot(scenario, {options.uav, options.camera, options.time_s});
  if (!cv::imwrite(options.output, frame.image)) {
    throw std::runtime_error("cannot write '" + options.output + "'");
  }
  const Eigen::Vector3d p_WC = frame.X_WC_true.translation();
  std::cout << "wrote " << options.output << ": " << scenario.uavs[options.uav].name << " "
            << frame.camera_name << " camera at t=" << frame.time_s << " s from p_WC=(" << p_WC.x()
            << ", " << p_WC.y() << ", " << p_WC.z() << ") m, seed " << scenario.seed << "\n";
}

}  // namespace

void AddSnapshotVerb(CLI::App& app) {
  auto options = std::make_shared<SnapshotOptions>();
  CLI::App* verb = app.add_subcommand("snapshot", "Render what a UAV's camera sees in a scenario");
  verb->add_option("--scenario", options->scenario, "scenario XML (sim/SCENARIO_FORMAT.md)")
      ->required()
      ->check(CLI::ExistingFile);
  verb->add_option("--seed", options->seed, "seed (default: the scenario's)");
  verb->add_option("--uav", options->uav, "UAV index, 0-based")->check(NotNegative());
  verb->add_option("--time", options->time_s, "sim time to render at, seconds")
      ->check(NotNegative());
  verb->add_option("--camera", options->camera, "camera name (forward, manipulator, ...)");
  verb->add_option("-o,--output", options->output, "PNG file to write")->required();
  verb->callback([options] { RunSnapshot(*options); });
}

}  // namespace talon::tools
