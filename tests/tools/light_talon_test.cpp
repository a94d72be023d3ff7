// The light `talon` and the libexec/talon-heavy it hands command lines to (tools/README.md,
// "What links where"): which shared libraries each one's ELF file needs, that the light verbs
// run without talon-heavy, and what a missing or broken talon-heavy looks like to the user.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "talon_runner.hpp"
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;
using talon::tools::test::CommandResult;
using talon::tools::test::Contains;
using talon::tools::test::FreshTestDir;
using talon::tools::test::RunCommand;
using talon::tools::test::Talon;

// The NEEDED entries of an ELF file's dynamic section: the shared libraries the loader must find
// and resolve before main, whatever the command line.
std::vector<std::string> NeededLibraries(const std::string& elf_path) {
  const CommandResult dynamic = RunCommand("readelf --dynamic --wide '" + elf_path + "'");
  EXPECT_EQ(dynamic.exit_code, 0) << dynamic.output;
  std::vector<std::string> needed;
  std::istringstream lines(dynamic.output);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t open = line.find('[');
    const std::size_t close = line.rfind(']');
    if (Contains(line, "(NEEDED)") && open != std::string::npos && close > open)
      needed.push_back(line.substr(open + 1, close - open - 1));
  }
  return needed;
}

bool NeedsOneOf(const std::vector<std::string>& needed, const std::vector<std::string>& prefixes) {
  return std::ranges::any_of(needed, [&](const std::string& library) {
    return std::ranges::any_of(prefixes,
                               [&](const std::string& p) { return library.starts_with(p); });
  });
}

// What pulls in the ~250 libraries (gstreamer, ffmpeg, ...) that made talon start slowly.
const std::vector<std::string> kHeavyLibraries = {"libopencv_imgcodecs", "libopencv_videoio",
                                                  "libopencv_dnn",       "libgstreamer",
                                                  "libavcodec",          "libavformat"};

std::string Joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words)
    text += word + ' ';
  return text;
}

TEST(TalonLinks, LightExecutableNeedsNeitherOpenCvsMediaModulesNorWhatTheyPullIn) {
  const std::vector<std::string> needed = NeededLibraries(TALON_EXECUTABLE);
  ASSERT_TRUE(NeedsOneOf(needed, {"libc.so"})) << "no NEEDED entries read: " << Joined(needed);
  EXPECT_FALSE(NeedsOneOf(needed, kHeavyLibraries)) << Joined(needed);
}

TEST(TalonLinks, HeavyExecutableKeepsEveryLibrary) {
  const std::vector<std::string> needed = NeededLibraries(TALON_HEAVY_EXECUTABLE);
  for (const std::string library : {"libopencv_imgcodecs", "libopencv_videoio", "libopencv_dnn"})
    EXPECT_TRUE(NeedsOneOf(needed, {library})) << library << " missing from " << Joined(needed);
}

// A folder holding a copy of `talon` alone, without the libexec/talon-heavy it execs.
fs::path LoneTalon(const std::string& name) {
  const fs::path dir = FreshTestDir(name);
  fs::copy_file(TALON_EXECUTABLE, dir / "talon");
  fs::permissions(dir / "talon", fs::perms::owner_all);
  return dir;
}

int LineCount(const std::string& text) {
  return static_cast<int>(std::ranges::count(text, '\n'));
}

TEST(LightTalon, RunsTheLightVerbsWithoutTalonHeavy) {
  // Given talon without talon-heavy beside it,
  const fs::path dir = LoneTalon("LightTalon_RunsTheLightVerbs");
  const std::string talon = (dir / "talon").string() + " ";
  const std::string tree = std::string(TALON_TREES_DIR) + "/mbzirc_single.xml";
  const std::string trace = (dir / "trace.jsonl").string();
  // when each light verb runs, then it does its work and exits 0.
  for (const std::string& arguments : std::vector<std::string>{
           "check " + tree, "nodes TakeOff",
           "dry-run --quiet --ticks 3 --trace " + trace + " " + tree, "view --tty " + trace,
           "view " + trace + " -o " + (dir / "view.html").string()}) {
    const CommandResult run = RunCommand(talon + arguments);
    EXPECT_EQ(run.exit_code, 0) << arguments << "\n" << run.output;
  }
  EXPECT_TRUE(fs::exists(dir / "view.html"));
}

TEST(LightTalon, SaysInOneLineThatTalonHeavyIsMissing) {
  const fs::path dir = LoneTalon("LightTalon_TalonHeavyMissing");
  for (const std::string arguments : {"run --help", "--help", "campaign merge"}) {
    const CommandResult run = RunCommand((dir / "talon").string() + " " + arguments);
    EXPECT_EQ(run.exit_code, 1) << arguments << "\n" << run.output;
    EXPECT_EQ(LineCount(run.output), 1) << run.output;
    EXPECT_TRUE(Contains(
        run.output, "talon: error: cannot start " + (dir / "libexec" / "talon-heavy").string()))
        << run.output;
  }
}

TEST(LightTalon, SaysInOneLineThatTalonHeavyIsBroken) {
  // Given a talon-heavy that is no executable (a half-copied file, say),
  const fs::path dir = LoneTalon("LightTalon_TalonHeavyBroken");
  fs::create_directories(dir / "libexec");
  std::ofstream(dir / "libexec" / "talon-heavy") << "not an executable\n";
  fs::permissions(dir / "libexec" / "talon-heavy", fs::perms::owner_all);
  // when a heavy verb is asked for, then one line says so and the exit code is 1.
  const CommandResult run = RunCommand((dir / "talon").string() + " snapshot --help");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_EQ(LineCount(run.output), 1) << run.output;
  EXPECT_TRUE(Contains(run.output, "talon: error: cannot start ")) << run.output;
}

TEST(LightTalon, HandsEveryOtherCommandLineToTalonHeavy) {
  // --help lists every verb, light or heavy,
  const CommandResult help = Talon("--help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  for (const std::string verb : {"campaign", "check", "dataset", "detect", "dry-run", "evaluate",
                                 "nodes", "plan", "run", "snapshot", "test", "trace", "view"})
    EXPECT_TRUE(Contains(help.output, "\n  " + verb + " ")) << verb << "\n" << help.output;
  // a mistyped verb is bad usage with the nearest verb,
  const CommandResult typo = Talon("rn");
  EXPECT_EQ(typo.exit_code, 2) << typo.output;
  EXPECT_TRUE(Contains(typo.output, "did you mean 'run'?")) << typo.output;
  // and a heavy verb's own usage error comes back with its exit code.
  const CommandResult bad = Talon("plan --no-such-option");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_TRUE(Contains(bad.output, "talon plan: ")) << bad.output;
}

}  // namespace
