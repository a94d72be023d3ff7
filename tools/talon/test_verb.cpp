#include "tools/talon/test_verb.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sim/scenario_error.hpp"
#include "sim/scenario_loader.hpp"
#include "tools/mission/detector_choice.hpp"
#include "tools/mission/expectation_check.hpp"
#include "tools/mission/mission_config.hpp"
#include "tools/mission/mission_run.hpp"
#include "tools/talon/verb_failed.hpp"

namespace talon::tools {
namespace {

namespace fs = std::filesystem;

struct TestOptions {
  std::vector<std::string> inputs;
  int jobs = 1;
  std::string tree_path = "trees/mbzirc_single.xml";
  std::string mission_path;
  std::string detector = "colour";
  std::optional<std::uint64_t> seed;
};

/// One mission to fly: a scenario file loaded for one seed, and what became of it.
struct Flight {
  std::size_t test = 0;
  sim::Scenario scenario;
  bool done = false;
  std::optional<MissionSummary> summary;
  std::string error;                       ///< The mission stopped on an exception.
  std::optional<std::string> setup_error;  ///< RunMission refused the input: exit 2.
};

/// One scenario file: its expectations and the flights (one per seed) that test them.
struct ScenarioTest {
  std::string file;
  std::string name;
  std::vector<sim::ExpectationSpec> expectations;
  std::vector<std::size_t> flights;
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

sim::Scenario Load(const std::string& file, std::optional<std::uint64_t> seed) {
  try {
    return sim::LoadScenario(file, seed);
  } catch (const sim::ScenarioError& error) {
    BadInput(error.what());
  }
}

/// The seeds a scenario's expectations ask for (their union), or `--seed`'s alone, or the
/// scenario's own seed when no expectation names any.
std::vector<std::uint64_t> SeedsToFly(const sim::Scenario& scenario,
                                      std::optional<std::uint64_t> seed) {
  if (seed) return {*seed};
  std::vector<std::uint64_t> seeds;
  for (const sim::ExpectationSpec& expect : scenario.expectations)
    seeds.insert(seeds.end(), expect.seeds.begin(), expect.seeds.end());
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  if (seeds.empty()) seeds.push_back(scenario.seed);
  return seeds;
}

/// Loads every scenario for every seed before any flight, so bad input stops the run at once.
void LoadTests(const std::vector<std::string>& files, std::optional<std::uint64_t> seed,
               std::vector<ScenarioTest>& tests, std::vector<Flight>& flights) {
  for (const std::string& file : files) {
    const sim::Scenario first = Load(file, seed);
    if (first.expectations.empty()) BadInput(file + ": has no <expect>: nothing to test");
    ScenarioTest test{file, first.name, first.expectations, {}};
    for (const std::uint64_t flown_seed : SeedsToFly(first, seed)) {
      test.flights.push_back(flights.size());
      Flight flight;
      flight.test = tests.size();
      flight.scenario = Load(file, flown_seed);
      flights.push_back(std::move(flight));
    }
    tests.push_back(std::move(test));
  }
}

void Fly(const TestOptions& options, const MissionConfig& mission, Flight& flight) {
  MissionRunRequest request;
  request.tree_path = options.tree_path;
  request.scenario_path = flight.scenario.source_path;
  request.mission = mission;
  try {
    flight.summary = RunMission(request, flight.scenario);
  } catch (const MissionSetupError& error) {
    flight.setup_error = "cannot fly " + flight.scenario.source_path + ": " + error.what();
  } catch (const std::exception& error) {
    // A broken invariant in one mission fails that run; the others still fly.
    flight.error = "the mission stopped on an error: " + std::string(error.what());
  }
}

/// Why one run does not meet one expectation (empty: it does).
std::vector<std::string> RunFailures(const Flight& flight, const sim::ExpectationSpec& expect,
                                     const std::string& file) {
  if (!flight.summary) return {flight.error};
  return CheckExpectations(*flight.summary, {expect}, file);
}

/// Each expectation over its seeds: the share of runs meeting it against its threshold.
std::vector<std::string> TestFailures(const TestOptions& options, const ScenarioTest& test,
                                      const std::vector<Flight>& flights) {
  std::vector<std::string> failures;
  for (const sim::ExpectationSpec& expect : test.expectations) {
    int runs = 0;
    int met = 0;
    std::string examples;
    for (const std::size_t index : test.flights) {
      const Flight& flight = flights[index];
      const bool asked =
          options.seed || expect.seeds.empty() ||
          std::binary_search(expect.seeds.begin(), expect.seeds.end(), flight.scenario.seed);
      if (!asked) continue;
      ++runs;
      const std::vector<std::string> failed = RunFailures(flight, expect, test.file);
      if (failed.empty()) {
        ++met;
      } else if (examples.size() < 600) {
        examples += "; seed " + std::to_string(flight.scenario.seed) + ": " + failed.front();
      }
    }
    const int needed = static_cast<int>(std::ceil(expect.min_success_rate * runs - 1e-9));
    if (met >= needed) continue;
    char head[200];
    std::snprintf(head, sizeof head, "%s:%d: %d of %d runs met this <expect>, %d needed (%g)",
                  test.file.c_str(), expect.line, met, runs, needed, expect.min_success_rate);
    failures.push_back(head + examples);
  }
  return failures;
}

/// The test's verdict line, then a line per seed flown.
std::string Report(const TestOptions& options, const ScenarioTest& test,
                   const std::vector<Flight>& flights, bool& passed) {
  const std::vector<std::string> failures = TestFailures(options, test, flights);
  passed = failures.empty();
  std::vector<double> wall_s;
  for (const std::size_t index : test.flights) {
    if (flights[index].summary) wall_s.push_back(flights[index].summary->wall_time_s);
  }
  char line[256];
  std::snprintf(line, sizeof line, "%s %s (%zu %s, %.1f s wall)", passed ? "PASS" : "FAIL",
                test.name.c_str(), test.flights.size(), test.flights.size() == 1 ? "seed" : "seeds",
                std::accumulate(wall_s.begin(), wall_s.end(), 0.0));
  std::string text = line;
  for (const std::string& failure : failures)
    text += "\n  " + failure;
  for (const std::size_t index : test.flights) {
    const Flight& flight = flights[index];
    text += "\n  seed " + std::to_string(flight.scenario.seed) + ": " +
            (flight.summary ? flight.summary->OneLine() : flight.error);
  }
  return text;
}

/// Flies every flight on `jobs` threads, each taking the next unflown one; each mission owns
/// its World, tree and platform, so missions share nothing. A test's lines are printed, in
/// the order given, as soon as it and every earlier test have finished. Stops taking new
/// flights after a setup error (a bad tree fails every scenario alike).
int FlyAll(const TestOptions& options, const MissionConfig& mission,
           std::vector<ScenarioTest>& tests, std::vector<Flight>& flights) {
  std::mutex mutex;
  std::condition_variable finished;
  std::size_t next = 0;
  bool stop = false;
  const auto work = [&] {
    for (;;) {
      std::size_t index = 0;
      {
        const std::lock_guard lock(mutex);
        if (stop || next == flights.size()) return;
        index = next++;
      }
      Fly(options, mission, flights[index]);
      const std::lock_guard lock(mutex);
      flights[index].done = true;
      if (flights[index].setup_error) stop = true;
      finished.notify_all();
    }
  };
  const int thread_count = std::min<int>(options.jobs, static_cast<int>(flights.size()));
  std::vector<std::thread> workers;
  for (int i = 0; i < thread_count; ++i)
    workers.emplace_back(work);
  int passed_count = 0;
  std::optional<std::string> setup_error;
  {
    std::unique_lock lock(mutex);
    for (const ScenarioTest& test : tests) {
      const auto test_done = [&] {
        return std::all_of(test.flights.begin(), test.flights.end(),
                           [&](std::size_t k) { return flights[k].done; });
      };
      finished.wait(lock, [&] { return test_done() || stop; });
      for (const std::size_t k : test.flights) {
        if (flights[k].setup_error && !setup_error) setup_error = flights[k].setup_error;
      }
      if (setup_error || !test_done()) break;
      bool passed = false;
      std::cout << Report(options, test, flights, passed) << std::endl;
      passed_count += passed ? 1 : 0;
    }
  }
  for (std::thread& worker : workers)
    worker.join();
  if (setup_error) BadInput(*setup_error);
  return passed_count;
}

void Test(const TestOptions& options) {
  if (!fs::is_regular_file(options.tree_path)) {
    BadInput("no tree file '" + options.tree_path +
             "' (the default is relative to the current directory; give --tree FILE)");
  }
  MissionConfig mission;
  if (!options.mission_path.empty()) {
    try {
      mission = LoadMissionConfig(options.mission_path);
    } catch (const std::invalid_argument& error) {
      BadInput(error.what());
    }
  }
  try {
    ParseDetectorChoice(options.detector).ApplyTo(mission.runtime.perception);
  } catch (const std::invalid_argument& error) {
    BadInput(error.what());
  }
  std::vector<ScenarioTest> tests;
  std::vector<Flight> flights;
  LoadTests(ScenarioFiles(options.inputs), options.seed, tests, flights);
  const int passed = FlyAll(options, mission, tests, flights);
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
  verb->add_option("--mission", options->mission_path,
                   "mission configuration JSON: balloon colours and count (trees/missions/; "
                   "default: five green balloons)");
  verb->add_option("--detector", options->detector,
                   "balloon detector: colour, or dnn:MODEL.onnx (tools/training/)")
      ->capture_default_str();
  verb->add_option("--seed", options->seed,
                   "fly only this seed (default: each <expect>'s seeds, or the scenario's)");
  verb->callback([options] { Test(*options); });
}

}  // namespace talon::tools
