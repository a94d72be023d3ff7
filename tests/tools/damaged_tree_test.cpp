// `talon check` and `talon dry-run` on trees that used to hang them: an include of a device
// that never ends, a tag of megabytes, an element of 100,000 attributes. Each now finishes
// with its problem as `file:line:col: error: ...` and exit 1, the code of every load error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "talon_runner.hpp"

namespace {

using talon::tools::test::CommandResult;
using talon::tools::test::Talon;

std::string WriteTree(const std::string& name, const std::string& body) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("talon_damaged_tree_" + name + ".xml")).string();
  std::ofstream(path) << "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\">\n"
                      << body << "\n</root>\n";
  return path;
}

// Both verbs fail on `path` with `problem` named at `where` (file, and line:col if any).
void ExpectLoadError(const std::string& path, const std::string& where,
                     const std::string& problem) {
  for (const std::string verb : {"check ", "dry-run "}) {
    const CommandResult run = Talon(verb + path);
    EXPECT_EQ(run.exit_code, 1) << verb << path << "\n" << run.output.substr(0, 500);
    EXPECT_NE(run.output.find(path + where + ": error: " + problem), std::string::npos)
        << verb << path << "\n"
        << run.output.substr(0, 500);
  }
}

TEST(DamagedTree, AnIncludeOfADeviceIsALoadError) {
  for (const std::string device : {"/dev/zero", "/dev/urandom"}) {
    const std::string path =
        WriteTree("include_device", "  <include path=\"" + device +
                                        "\"/>\n  <BehaviorTree ID=\"T\"><AlwaysSuccess/>"
                                        "</BehaviorTree>");
    ExpectLoadError(path, ":2:12",
                    "cannot read included file '" + device + "': is not a regular file");
  }
}

TEST(DamagedTree, AFileOverTheSizeCapIsALoadError) {
  const std::string tag(16 << 20, 'A');
  const std::string path =
      WriteTree("16mb_tag", "<BehaviorTree ID=\"T\"><" + tag + "/></BehaviorTree>");
  ExpectLoadError(path, "", "is larger than 8 MiB, the most a tree file may be");
}

TEST(DamagedTree, AMegabyteTagIsAnUnknownTypeWithoutASuggestion) {
  // Measuring its distance to every node type's name took seconds per megabyte.
  const std::string tag(4 << 20, 'A');
  const std::string path =
      WriteTree("4mb_tag", "<BehaviorTree ID=\"T\"><" + tag + "/></BehaviorTree>");
  ExpectLoadError(path, ":2:22", "unknown node type 'AAAA");
}

TEST(DamagedTree, AHundredThousandAttributesAreEachReported) {
  // Each problem's column was counted from the start of its line: quadratic on one long line.
  std::string attributes;
  for (int i = 0; i < 100000; ++i)
    attributes += " a" + std::to_string(i) + "=\"1\"";
  const std::string path = WriteTree("many_attributes", "<BehaviorTree ID=\"T\"><AlwaysSuccess" +
                                                            attributes + "/></BehaviorTree>");
  ExpectLoadError(path, ":2:37", "unknown port 'a0' on AlwaysSuccess");
  const CommandResult run = Talon("check " + path);
  EXPECT_NE(run.output.find("talon check: 100000 problems in 1 of 1 file"), std::string::npos);
}

TEST(DamagedTree, ADuplicateAmongManyAttributesIsStillFound) {
  // Past 16 attributes duplicates are found with a set rather than a scan.
  std::string attributes;
  for (int i = 0; i < 40; ++i)
    attributes += " a" + std::to_string(i) + "=\"1\"";
  const std::string path =
      WriteTree("duplicate_attribute", "<BehaviorTree ID=\"T\"><AlwaysSuccess" + attributes +
                                           " a3=\"2\"/></BehaviorTree>");
  const CommandResult run = Talon("check " + path);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("duplicate attribute 'a3'"), std::string::npos) << run.output;
}

}  // namespace
