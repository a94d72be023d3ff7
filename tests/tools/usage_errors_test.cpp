// How `talon` answers a command line it cannot use (tools/talon/usage_errors.cpp): exit 2, as
// the README documents for bad usage, with one line that says what is wrong; never CLI11's own
// exit codes (104 for a value that does not convert, 106 for a missing verb, ...).
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "talon_runner.hpp"
#include "test_files.hpp"

namespace {

using talon::tools::test::CommandResult;
using talon::tools::test::Contains;
using talon::tools::test::Talon;

const std::string kTree = std::string(TALON_TREES_DIR) + "/mbzirc_single.xml";

int LineCount(const std::string& output) {
  return static_cast<int>(std::count(output.begin(), output.end(), '\n'));
}

struct UsageRow {
  std::string arguments;
  std::string message_part;
};

TEST(TalonUsage, EveryParseErrorExitsTwoWithOneLine) {
  const std::vector<UsageRow> rows = {
      {"", "talon: expected a verb: campaign, check,"},
      {"chek " + kTree, "'chek' is not a verb (the verbs are campaign,"},
      {"chek " + kTree, "did you mean 'check'?"},
      {"--bogus", "unknown option '--bogus'; expected a verb"},
      {"dry-run " + kTree + " --ticks 99999999999", "talon dry-run: Could not convert: --ticks"},
      {"dry-run " + kTree + " --ticks ten", "Could not convert: --ticks = ten"},
      {"dry-run", "talon dry-run: file is required"},
      {"dry-run " + kTree + " --rate-hz", "--rate-hz"},
      {"check " + kTree + " --bogus", "talon check: The following argument was not expected"},
      {"run --tree " + kTree, "talon run: --scenario is required"},
      {"plan --resolution 12", "talon plan: --resolution: '12' is not WIDTHxHEIGHT"},
      {"snapshot --time -1", "talon snapshot: --time: '-1' is negative; expected 0 or more"},
      {"campaign --jobs 0", "talon campaign: --jobs: Value 0 not in range 1 to 256"},
      {"campaign --bogus", "talon campaign: The following argument was not expected: --bogus"},
      {"campaign merge", "talon campaign merge: folders is required"},
  };
  for (const UsageRow& row : rows) {
    const CommandResult run = Talon(row.arguments);
    EXPECT_EQ(run.exit_code, 2) << "talon " << row.arguments << "\n" << run.output;
    EXPECT_EQ(LineCount(run.output), 1) << "talon " << row.arguments << "\n" << run.output;
    EXPECT_TRUE(Contains(run.output, row.message_part)) << "talon " << row.arguments << "\n"
                                                        << run.output;
  }
}

TEST(TalonUsage, NonFiniteNumbersAreBadUsage) {
  for (const std::string value : {"inf", "-inf", "nan", "1e999", "infinity"}) {
    const CommandResult run = Talon("dry-run " + kTree + " --ticks 1 --quiet --rate-hz " + value);
    EXPECT_EQ(run.exit_code, 2) << value << "\n" << run.output;
    EXPECT_TRUE(
        Contains(run.output, "talon dry-run: --rate-hz: '" + value + "' is not a finite number"))
        << run.output;
  }
  // A finite rate still runs.
  EXPECT_EQ(Talon("dry-run " + kTree + " --ticks 2 --quiet --rate-hz 2.5e1").exit_code, 0);
}

// The verbs' floating-point options as their --help lists them ("--speed FLOAT=2 ...",
// "--start FLOAT x 2"): the name and how many values it takes.
std::vector<std::pair<std::string, int>> FloatOptions(const std::string& help) {
  std::vector<std::pair<std::string, int>> options;
  std::istringstream lines(help);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string names;
    std::string type;
    words >> names >> type;
    if (names.rfind("-", 0) != 0 || type.rfind("FLOAT", 0) != 0) continue;
    const std::string name = names.substr(names.rfind(',') + 1);
    options.emplace_back(name, Contains(line, " x 2") ? 2 : 1);
  }
  return options;
}

TEST(TalonUsage, EveryFloatingPointOptionOfEveryVerbRejectsInfinityAndNan) {
  // Given every verb's floating-point options, read from its own --help,
  int checked = 0;
  for (const std::string verb : {"campaign", "check", "detect", "dry-run", "nodes", "plan", "run",
                                 "snapshot", "test", "trace export", "view"}) {
    const CommandResult help = Talon(verb + " --help");
    ASSERT_EQ(help.exit_code, 0) << verb << "\n" << help.output;
    for (const auto& [option, count] : FloatOptions(help.output)) {
      for (const std::string value : {"inf", "nan"}) {
        // when one is given a non-finite value, then that is bad usage, whatever else is missing.
        const std::string arguments = verb + " " + option + (count == 2 ? " 1 " : " ") + value;
        const CommandResult run = Talon(arguments);
        EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.output;
        EXPECT_TRUE(Contains(run.output, option + ": '" + value + "' is not a finite number"))
            << arguments << "\n"
            << run.output;
        ++checked;
      }
    }
  }
  // 18 options today (14 of plan's, one each of dry-run, detect, snapshot and view): the count
  // guards against a --help this test no longer reads.
  EXPECT_GE(checked, 2 * 18);
}

TEST(TalonUsage, HelpAndVersionStillExitZero) {
  for (const std::string arguments : {"--help", "dry-run --help", "campaign --help", "--version"}) {
    const CommandResult run = Talon(arguments);
    EXPECT_EQ(run.exit_code, 0) << arguments << "\n" << run.output;
    EXPECT_FALSE(run.output.empty()) << arguments;
  }
}

}  // namespace
