#include "trace_verb.hpp"

#include <fstream>
#include <iostream>

#include "tools/viewer/btlog_export.hpp"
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
}

}  // namespace talon::tools
