#include "trace_verb.hpp"

#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "tools/frames/frame_overlay.hpp"
#include "tools/frames/frame_sidecar.hpp"
#include "tools/frames/frames_error.hpp"
#include "tools/viewer/btlog_export.hpp"
#include "tools/viewer/frame_index.hpp"
#include "tools/viewer/perfetto_export.hpp"
#include "tools/viewer/trace_file.hpp"
#include "verb_failed.hpp"

namespace talon::tools {
namespace {

struct ExportOptions {
  std::string trace_path;
  std::string perfetto_path;
  std::string btlog_path;
  int uav = 0;
};

[[noreturn]] void Fail(const std::string& message, int code) {
  std::cerr << "talon trace export: " << message << '\n';
  throw VerbFailed(code);
}

void WriteFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  if (!out || !out.write(content.data(), static_cast<std::streamsize>(content.size()))) {
    Fail("cannot write '" + path + "'", 1);
  }
}

void RunExport(const ExportOptions& options) {
  if (options.perfetto_path.empty() && options.btlog_path.empty()) {
    Fail("nothing to do: give --perfetto OUT.json and/or --btlog OUT.btlog", 2);
  }
  // Groot2 opens only files named *.btlog.
  if (!options.btlog_path.empty() && !options.btlog_path.ends_with(".btlog")) {
    Fail("--btlog '" + options.btlog_path + "' must end in .btlog (Groot2 opens no other)", 2);
  }
  viewer::Trace trace;
  try {
    trace = viewer::ReadTraceFile(options.trace_path);
  } catch (const viewer::TraceFormatError& error) {
    Fail(std::string("error: ") + error.what(), 2);  // bad input, as for every verb
  }
  for (const std::string& problem : trace.problems)
    std::cerr << "warning: " << problem << '\n';
  if (!options.perfetto_path.empty()) {
    WriteFile(options.perfetto_path, viewer::ToPerfetto(trace).dump() + "\n");
    std::cout << "talon trace export: wrote " << options.perfetto_path << '\n';
  }
  if (!options.btlog_path.empty()) {
    const viewer::TraceRun* run = trace.FindRun(options.uav);
    if (run == nullptr) Fail("the trace has no tree for UAV " + std::to_string(options.uav), 2);
    WriteFile(options.btlog_path, viewer::ToBtlog(*run));
    std::cout << "talon trace export: wrote " << options.btlog_path << " (UAV " << run->uav
              << ")\n";
  }
}

struct FramesOptions {
  std::string trace_path;
  std::string output_path;
  double at_s = 0.0;
  int uav = 0;
};

[[noreturn]] void FailFrames(const std::string& message, int code) {
  std::cerr << "talon trace frames: " << message << '\n';
  throw VerbFailed(code);
}

// The frame nearest --at, with the overlay drawn from its record, as a PNG.
void WriteAnnotatedFrame(const FramesOptions& options) {
  std::ifstream in(options.trace_path);
  if (!in) FailFrames("cannot read '" + options.trace_path + "'", 2);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(std::move(line));
  std::istringstream text([&] {
    std::string all;
    for (const std::string& line : lines)
      all += line + '\n';
    return all;
  }());
  try {
    viewer::ReadTrace(text, options.trace_path);
  } catch (const viewer::TraceFormatError& error) {
    FailFrames(std::string("error: ") + error.what(), 2);
  }
  const viewer::FrameIndex index = viewer::ReadFrameIndex(lines, options.trace_path);
  for (const std::string& problem : index.problems)
    std::cerr << "warning: " << problem << '\n';
  if (index.sidecar_name.empty()) {
    FailFrames("'" + options.trace_path +
                   "' keeps no camera frames (talon run --trace keeps them unless --frames-hz 0)",
               2);
  }
  const frames::FrameRecord* frame = index.Nearest(options.uav, options.at_s);
  if (frame == nullptr) {
    FailFrames("'" + options.trace_path + "' has no frame of UAV " + std::to_string(options.uav),
               2);
  }
  cv::Mat image;
  try {
    const frames::FrameSidecarReader sidecar(index.sidecar_path);
    char what[64];
    std::snprintf(what, sizeof what, "frame at t=%.3f s", frame->t_s);
    image = cv::imdecode(sidecar.Read(frame->image, what), cv::IMREAD_COLOR);
    if (image.empty() || image.cols != frame->width_px || image.rows != frame->height_px) {
      throw frames::FramesError("'" + index.sidecar_path + "': the " + what +
                                " does not decode to a " + std::to_string(frame->width_px) + "x" +
                                std::to_string(frame->height_px) +
                                " image: the sidecar is damaged");
    }
  } catch (const frames::FramesError& error) {
    FailFrames(std::string("error: ") + error.what(), 1);
  }
  frames::DrawFrameOverlay(*frame, image);
  bool written = false;
  try {
    written = cv::imwrite(options.output_path, image);
  } catch (const cv::Exception&) {
    written = false;  // an extension OpenCV cannot write
  }
  if (!written)
    FailFrames("cannot write '" + options.output_path + "' (a .png in a writable folder?)", 1);
  std::cout << "talon trace frames: wrote " << options.output_path << ", nearest "
            << viewer::DescribeFrame(*frame);
}

}  // namespace

void AddTraceVerb(CLI::App& app) {
  CLI::App* trace = app.add_subcommand("trace", "Work on trace files");
  trace->require_subcommand(1);
  auto options = std::make_shared<ExportOptions>();
  CLI::App* export_ = trace->add_subcommand(
      "export", "Convert a trace for Perfetto (Chrome trace events) or Groot2 (.btlog)");
  export_->add_option("trace", options->trace_path, "trace file (JSON lines, talon-trace)")
      ->required();
  export_->add_option("--perfetto", options->perfetto_path,
                      "write Chrome trace-event JSON here (ui.perfetto.dev, chrome://tracing)");
  export_->add_option("--btlog", options->btlog_path,
                      "write BehaviorTree.CPP's FileLogger2 log here (Groot2 replays it)");
  export_->add_option("--uav", options->uav, "which UAV's tree goes into the .btlog")
      ->capture_default_str();
  export_->callback([options] { RunExport(*options); });

  auto frames = std::make_shared<FramesOptions>();
  CLI::App* frames_ = trace->add_subcommand(
      "frames", "Write the camera frame nearest a time, with what perception saw drawn on it");
  frames_->add_option("trace", frames->trace_path, "trace file (JSON lines, talon-trace)")
      ->required();
  frames_->add_option("--at", frames->at_s, "mission time, s")->required();
  frames_->add_option("-o,--output", frames->output_path, "write the annotated frame here (.png)")
      ->required();
  frames_->add_option("--uav", frames->uav, "whose camera")->capture_default_str();
  frames_->callback([frames] { WriteAnnotatedFrame(*frames); });
}

}  // namespace talon::tools
