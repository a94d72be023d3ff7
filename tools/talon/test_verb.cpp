#include "tools/talon/test_verb.hpp"

#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sim/scenario_error.hpp"
#include "sim/scenario_loader.hpp"
#include "tools/mission/expectation_check.hpp"
#include "tools/mission/mission_run.hpp"
#include "tools/talon/verb_failed.hpp"

namespace talon::tools {
namespace {

namespace fs = std::filesystem;

struct TestOptions {
  std::vector<std::string> inputs;
  int jobs = 1;
  std::string tree_path = "trees/mbzirc_single.xml";
  std::optional<std::uint64_t> seed;
};

/// One scenario to fly, and what became of it once a worker has flown it.
struct ScenarioTest {
  sim::Scenario scenario;
  bool done = false;
  std::string line;  ///< The PASS or FAIL line.
  bool passed = false;
  std::optional<std::string> setup_error;  ///< RunMission refused the input: exit 2.
};

[[noreturn]] void BadInput(const std::string& message) {
  std::cerr << "talon test: " << message << "\n";
  throw VerbFailed(2);
}

/// The scenario files the arguments name: a file as given, a directory as its *.xml, sorted.
std::vector<std::string> ScenarioFiles(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const std::string& input : inputs) {
    std::error_code error;
    if (fs::is_directory(input, error)) {
      std::vector<std::string> in_dir;
      for (const fs::directory_entry& entry : fs::directory_iterator(input)) {
        if (entry.is_regular_file() && entry.path().extension() == ".xml") {
          in_dir.push_back(entry.path().string());
        }
      }
      if (in_dir.empty()) BadInput(input + ": no *.xml scenario in this directory");
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::is_regular_file(input, error)) {
      files.push_back(input);
    } else {
      BadInput(input + ": no such scenario file or directory");
    }
  }
  return files;
}

/// Loads every scenario before any flight, so bad input stops the run at once.
std::vector<ScenarioTest> LoadTests(const std::vector<std::string>& files,
                                    std::optional<std::uint64_t> seed) {
  std::vector<ScenarioTest> tests;
  for (const std::string& file : files) {
    ScenarioTest test;
    try {
      test.scenario = sim::LoadScenario(file, seed);
    } catch (const sim::ScenarioError& error) {
      BadInput(error.what());
    }
    if (test.scenario.expectations.empty()) BadInput(file + ": has no <expect>: nothing to test");
    tests.push_back(std::move(test));
  }
  return tests;
}

std::string PassLine(const std::string& name, const MissionSummary& summary) {
  char line[256];
  std::snprintf(line, sizeof line, "PASS %s (%.1f s mission, %.1f s wall)", name.c_str(),
                summary.mission_time_s, summary.wall_time_s);
  return line;
}

std::string FailLine(const std::string& name, const std::vector<std::string>& reasons) {
  std::string line = "FAIL " + name + ":";
  for (std::size_t i = 0; i < reasons.size(); ++i)
    line += (i == 0 ? " " : "; ") + reasons[i];
  return line;
}

void Fly(const TestOptions& options, ScenarioTest& test) {
  MissionRunRequest request;
  request.tree_path = options.tree_path;
  request.scenario_path = test.scenario.source_path;
  const std::string& name = test.scenario.name;
  try {
    const MissionSummary summary = RunMission(request, test.scenario);
    const std::vector<std::string> failed =
        CheckExpectations(summary, test.scenario.expectations, test.scenario.source_path);
    test.passed = failed.empty();
    test.line = test.passed ? PassLine(name, summary) : FailLine(name, failed);
  } catch (const MissionSetupError& error) {
    test.setup_error = "cannot fly " + test.scenario.source_path + ": " + error.what();
  } catch (const std::exception& error) {
    // A broken invariant in one mission fails that scenario; the others still fly.
    test.line = FailLine(name, {"the mission stopped on an error: " + std::string(error.what())});
  }
}

/// Flies the tests on `jobs` threads, each taking the next unflown test; each mission owns
/// its World, tree and platform, so missions share nothing. Lines are printed in the order
/// given as soon as every earlier test has finished. Stops taking new tests after a setup
/// error (a bad tree fails every scenario alike).
void FlyAll(const TestOptions& options, std::vector<ScenarioTest>& tests) {
  std::mutex mutex;
  std::condition_variable finished;
  std::size_t next = 0;
  bool stop = false;
  const auto work = [&] {
    for (;;) {
      std::size_t index = 0;
      {
        const std::lock_guard lock(mutex);
        if (stop || next == tests.size()) return;
        index = next++;
      }
      Fly(options, tests[index]);
      const std::lock_guard lock(mutex);
      tests[index].done = true;
      if (tests[index].setup_error) stop = true;
      finished.notify_all();
    }
  };
  const int thread_count = std::min<int>(options.jobs, static_cast<int>(tests.size()));
  std::vector<std::thread> workers;
  for (int i = 0; i < thread_count; ++i)
    workers.emplace_back(work);
  std::size_t printed = 0;
  {
    std::unique_lock lock(mutex);
    while (printed < tests.size()) {
      finished.wait(lock, [&] { return tests[printed].done || (stop && printed >= next); });
      if (!tests[printed].done || tests[printed].setup_error) break;
      std::cout << tests[printed].line << std::endl;
      ++printed;
    }
  }
  for (std::thread& worker : workers)
    worker.join();
}

void Test(const TestOptions& options) {
  if (!fs::is_regular_file(options.tree_path)) {
    BadInput("no tree file '" + options.tree_path +
             "' (the default is relative to the current directory; give --tree FILE)");
  }
  std::vector<ScenarioTest> tests = LoadTests(ScenarioFiles(options.inputs), options.seed);
  FlyAll(options, tests);
  int passed = 0;
  for (const ScenarioTest& test : tests) {
    if (test.setup_error) BadInput(*test.setup_error);
    passed += test.passed ? 1 : 0;
  }
  const int failed = static_cast<int>(tests.size()) - passed;
  std::cout << passed << " passed, " << failed << " failed\n";
  if (failed > 0) throw VerbFailed(1);
}

}  // namespace

void AddTestVerb(CLI::App& app) {
  auto options = std::make_shared<TestOptions>();
  CLI::App* verb =
      app.add_subcommand("test", "Fly scenarios with <expect> elements and check the missions");
  verb->add_option("scenarios", options->inputs,
                   "scenario XML files, or directories of them (every *.xml, sorted)")
      ->required();
  verb->add_option("-j,--jobs", options->jobs, "missions flown at once, one thread each")
      ->check(CLI::Range(1, 256));
  verb->add_option("--tree", options->tree_path,
                   "mission tree XML (default: trees/mbzirc_single.xml, relative to the "
                   "current directory)");
  verb->add_option("--seed", options->seed, "seed for every scenario (default: each one's)");
  verb->callback([options] { Test(*options); });
}

}  // namespace talon::tools
