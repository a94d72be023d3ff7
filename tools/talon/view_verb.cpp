#include "view_verb.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "tools/frames/frame_sidecar.hpp"
#include "tools/frames/frames_error.hpp"
#include "tools/viewer/frame_index.hpp"
#include "tools/viewer/frame_page_data.hpp"
#include "tools/viewer/html_page.hpp"
#include "tools/viewer/trace_file.hpp"
#include "tools/viewer/tty_view.hpp"
#include "verb_failed.hpp"

namespace talon::tools {
namespace {

struct ViewOptions {
  std::string trace_path;
  std::string page_path;
  bool tty = false;
  double at_s = -1.0;
  std::string follow;
  int uav = 0;
  std::string frames_dir;
};

[[noreturn]] void Fail(const std::string& message, int code) {
  std::cerr << "talon view: " << message << '\n';
  throw VerbFailed(code);
}

std::vector<std::string> ReadLines(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail("cannot read '" + path + "'", 2);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(std::move(line));
  return lines;
}

viewer::Trace CheckedTrace(const std::vector<std::string>& lines, const std::string& path) {
  std::ostringstream text;
  for (const std::string& line : lines)
    text << line << '\n';
  std::istringstream in(text.str());
  try {
    viewer::Trace trace = viewer::ReadTrace(in, path);
    for (const std::string& problem : trace.problems)
      std::cerr << "warning: " << problem << '\n';
    return trace;
  } catch (const viewer::TraceFormatError& error) {
    Fail(std::string("error: ") + error.what(), 2);  // bad input, as for every verb
  }
}

void WritePage(const ViewOptions& options) {
  const std::vector<std::string> lines = ReadLines(options.trace_path);
  const viewer::Trace trace = CheckedTrace(lines, options.trace_path);
  std::ofstream out(options.page_path, std::ios::binary);
  if (!out) Fail("cannot write '" + options.page_path + "'", 1);
  const viewer::FrameIndex frames = viewer::ReadFrameIndex(lines, options.trace_path);
  for (const std::string& problem : frames.problems)
    std::cerr << "warning: " << problem << '\n';
  viewer::PageFrames page_frames;
  try {
    if (options.frames_dir.empty()) {
      page_frames = viewer::FramesForPage(frames);
    } else {
      namespace fs = std::filesystem;
      fs::create_directories(options.frames_dir);
      const fs::path page_dir = fs::absolute(options.page_path).parent_path();
      const viewer::FramesDir files{
          options.frames_dir,
          fs::relative(fs::absolute(options.frames_dir), page_dir).generic_string()};
      page_frames = viewer::FramesForPage(frames, &files);
    }
  } catch (const std::exception& error) {  // a folder or file that cannot be written
    Fail(std::string("--frames-dir: ") + error.what(), 1);
  }
  if (page_frames.meta["error"].is_string()) {
    std::cerr << "talon view: warning: " << page_frames.meta["error"].get<std::string>()
              << "; the page says so in its camera panel\n";
  }
  out << viewer::MakeViewerPage(lines, options.trace_path, page_frames);
  std::size_t ticks = 0;
  for (const viewer::TraceRun& run : trace.runs)
    ticks += run.ticks.size();
  std::cout << "talon view: wrote " << options.page_path << " (" << trace.runs.size()
            << " UAV tree(s), " << ticks << " ticks";
  if (!trace.problems.empty()) std::cout << ", " << trace.problems.size() << " damaged lines";
  if (!frames.empty()) std::cout << ", " << frames.records.size() << " frames";
  std::cout << ")\n";
}

// The frame nearest the tick shown, and what was detected in it. A trace that names a sidecar
// it does not have is bad input: the frames it promises cannot be shown.
void PrintNearestFrame(const std::vector<std::string>& lines, const ViewOptions& options, int uav,
                       double t_s) {
  const viewer::FrameIndex frames = viewer::ReadFrameIndex(lines, options.trace_path);
  if (frames.sidecar_name.empty()) {
    std::cout << "no camera frames in this trace (talon run --trace keeps them; --frames-hz 0 "
                 "did not)\n";
    return;
  }
  for (const std::string& problem : frames.problems)
    std::cerr << "warning: " << problem << '\n';
  const frames::FrameRecord* frame = frames.Nearest(uav, t_s);
  if (frame == nullptr) {
    std::cout << "no camera frame of UAV " << uav << " in this trace\n";
    return;
  }
  try {
    frames::FrameSidecarReader sidecar(frames.sidecar_path);
    sidecar.Read(frame->image, "nearest frame");
  } catch (const frames::FramesError& error) {
    Fail(std::string("error: ") + error.what(), 1);
  }
  std::cout << "nearest " << viewer::DescribeFrame(*frame);
}

void PrintInTerminal(const ViewOptions& options) {
  const std::vector<std::string> lines = ReadLines(options.trace_path);
  const viewer::Trace trace = CheckedTrace(lines, options.trace_path);
  const viewer::TraceRun* run = trace.FindRun(options.uav);
  if (run == nullptr) Fail("the trace has no tree for UAV " + std::to_string(options.uav), 2);
  if (!options.follow.empty()) {
    const viewer::TraceNode* node = run->FindNode(options.follow);
    if (node == nullptr) {
      Fail("--follow '" + options.follow + "' names no node (give a uid, a name or a path)", 2);
    }
    std::cout << "UAV " << run->uav << "  " << node->path << " (uid " << node->uid << ")\n"
              << viewer::PrintNodeChanges(*run, *node, std::max(0.0, options.at_s));
    return;
  }
  const std::size_t k = options.at_s < 0.0 && !run->ticks.empty() ? run->ticks.size() - 1
                                                                  : run->TickIndexAt(options.at_s);
  std::cout << viewer::PrintRunAt(*run, k, isatty(STDOUT_FILENO) != 0);
  if (options.at_s >= 0.0) PrintNearestFrame(lines, options, run->uav, options.at_s);
}

void RunView(const ViewOptions& options) {
  if (options.tty == !options.page_path.empty()) {
    Fail("give either -o VIEW.html (the page) or --tty (the terminal view)", 2);
  }
  if (options.tty && !options.frames_dir.empty()) Fail("--frames-dir is for the page (-o)", 2);
  if (options.tty) {
    PrintInTerminal(options);
  } else {
    WritePage(options);
  }
}

}  // namespace

void AddViewVerb(CLI::App& app) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* view = app.add_subcommand(
      "view", "Show a trace: a self-contained HTML page (-o) or the tree in the terminal (--tty)");
  view->add_option("trace", options->trace_path, "trace file (JSON lines, talon-trace)")
      ->required();
  view->add_option("-o,--output", options->page_path, "write the viewer page here (.html)");
  view->add_flag("--tty", options->tty, "print the tree with status marks instead");
  view->add_option("--at", options->at_s, "mission time to show, s (default: the last tick)");
  view->add_option("--follow", options->follow,
                   "print this node's status changes (uid, name or path) from --at on");
  view->add_option("--uav", options->uav, "which UAV's tree (--tty)")->capture_default_str();
  view->add_option("--frames-dir", options->frames_dir,
                   "write the kept frames' JPEGs into this folder, which the page loads them "
                   "from (keep it beside the page), instead of embedding them (-o)");
  view->callback([options] { RunView(*options); });
}

}  // namespace talon::tools
