#include "tools/talon/dataset_verb.hpp"

#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tools/dataset/dataset_writer.hpp"
#include "tools/talon/verb_failed.hpp"

namespace talon::tools {
namespace {

struct DatasetOptions {
  std::string out;
  int count = 0;
  std::uint64_t seed = 1;
  std::string size = "640x480";
  double hfov_deg = 90.0;
};

void ParseSize(const std::string& text, DatasetParams& params) {
  std::istringstream in(text);
  char x = 0;
  if (!(in >> params.width_px >> x >> params.height_px) || (x != 'x' && x != 'X') ||
      !(in >> std::ws).eof()) {
    throw std::invalid_argument("--size: '" + text + "' is not WIDTHxHEIGHT, e.g. 640x480");
  }
}

// The command that remakes this data set, for its manifest.
std::string CommandLine(const DatasetOptions& options) {
  std::ostringstream out;
  out << "talon dataset --out " << options.out << " --count " << options.count << " --seed "
      << options.seed << " --size " << options.size << " --hfov " << options.hfov_deg;
  return out.str();
}

void RunDataset(const DatasetOptions& options) {
  DatasetParams params;
  DatasetWriteStats stats;
  try {
    params.seed = options.seed;
    params.count = options.count;
    params.hfov_deg = options.hfov_deg;
    ParseSize(options.size, params);
    params.Validate();
    stats = WriteDataset(params, options.out, CommandLine(options), std::cerr);
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "talon dataset: %s\n", error.what());
    throw VerbFailed(2);
  }
  std::printf("wrote %s: %d images (%d rendered, %d kept), %d negative, %d boxes, %.1f images/s\n",
              options.out.c_str(), params.count, stats.rendered, stats.skipped, stats.negatives,
              stats.boxes, stats.render_s > 0 ? stats.rendered / stats.render_s : 0.0);
}

}  // namespace

void AddDatasetVerb(CLI::App& app) {
  auto options = std::make_shared<DatasetOptions>();
  CLI::App* verb = app.add_subcommand(
      "dataset", "Render a labelled balloon data set (YOLO and COCO labels) with the simulator");
  verb->add_option("--out", options->out,
                   "folder to write (resumes one made with the same options)")
      ->required();
  verb->add_option("--count", options->count, "number of images")->required();
  verb->add_option("--seed", options->seed, "seed of every random choice")->capture_default_str();
  verb->add_option("--size", options->size, "image size WIDTHxHEIGHT")->capture_default_str();
  verb->add_option("--hfov", options->hfov_deg, "horizontal field of view, degrees")
      ->capture_default_str();
  verb->callback([options] { RunDataset(*options); });
}

}  // namespace talon::tools
