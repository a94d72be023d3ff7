// A mission cannot reach the simulator's truth: nodes/ sees its vehicle only through
// nodes::Platform, which carries estimates, never ground truth (DESIGN.md, the one-way flow).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "nodes/platform/platform.hpp"

namespace talon::nodes {
namespace {

namespace fs = std::filesystem;

/// The lines of `text` that include a header of a library nodes/ must not see.
std::vector<std::string> ForbiddenIncludes(const std::string& text) {
  std::vector<std::string> hits;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t hash = line.find_first_not_of(" \t");
    if (hash == std::string::npos || line[hash] != '#') continue;
    if (line.find("include") == std::string::npos) continue;
    for (const char* prefix : {"\"sim/", "<sim/", "\"tools/", "<tools/"}) {
      if (line.find(prefix) != std::string::npos) hits.push_back(line);
    }
  }
  return hits;
}

TEST(PlatformBoundary, TheIncludeScannerFindsWhatItLooksFor) {
  // The scanner itself can fail: it must catch both spellings and ignore other headers.
  EXPECT_EQ(ForbiddenIncludes("#include \"sim/world/world.hpp\"\n").size(), 1u);
  EXPECT_EQ(ForbiddenIncludes("  #  include <tools/sim_platform.hpp>\n").size(), 1u);
  EXPECT_TRUE(ForbiddenIncludes("#include \"control/sim_like.hpp\"\n// sim/ only here\n").empty());
}

TEST(PlatformBoundary, NodesSourcesIncludeNeitherSimNorTools) {
  const fs::path root = fs::path(TALON_SOURCE_DIR) / "nodes";
  ASSERT_TRUE(fs::is_directory(root)) << root;
  int files = 0;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root)) {
    const std::string extension = entry.path().extension().string();
    if (!entry.is_regular_file() ||
        (extension != ".hpp" && extension != ".cpp" && extension != ".h")) {
      continue;
    }
    ++files;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    for (const std::string& line : ForbiddenIncludes(text.str())) {
      ADD_FAILURE() << entry.path().string() << ": " << line;
    }
  }
  // A wrong path would pass vacuously: the library has well over ten sources.
  EXPECT_GT(files, 10);
}

TEST(PlatformBoundary, NodesLibraryDoesNotLinkTheSimulator) {
  std::ifstream in(fs::path(TALON_SOURCE_DIR) / "nodes" / "CMakeLists.txt");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().find("talon_sim"), std::string::npos);
  EXPECT_EQ(text.str().find("talon_tools"), std::string::npos);
}

template <typename T>
concept HasTruthBalloonId = requires(T r) {
  r.truth_balloon_id;
};
template <typename T>
concept HasBalloonId = requires(T r) {
  r.balloon_id;
};
template <typename T>
concept HasTruePosition = requires(T r) {
  r.p_WB_true;
};
/// The simulator's frames carry the pose they were rendered from (sim::CameraFrame and
/// sim::DepthFrame name it X_WC_true) for traces; a Platform's images must not.
template <typename T>
concept HasTrueCameraPose = requires(T r) {
  r.X_WC_true;
};

struct ReadingWithTruth {
  int truth_balloon_id = 0;
};
struct FrameWithTruth {
  Eigen::Isometry3d X_WC_true;
};

// The concepts are not vacuous: a struct with the field satisfies them.
static_assert(HasTruthBalloonId<ReadingWithTruth>);
static_assert(HasTrueCameraPose<FrameWithTruth>);
// A depth image says how far each pixel is, not which balloon, nor from where truly.
static_assert(!HasTruthBalloonId<DepthImage>);
static_assert(!HasBalloonId<DepthImage>);
static_assert(!HasTrueCameraPose<DepthImage>);
static_assert(!HasTrueCameraPose<CameraImage>);
static_assert(!HasTruePosition<PoseEstimate>);

TEST(PlatformBoundary, DepthImageCarriesNoTruth) {
  EXPECT_FALSE(HasTruthBalloonId<DepthImage>);
  EXPECT_FALSE(HasTrueCameraPose<DepthImage>);
  EXPECT_TRUE(HasTrueCameraPose<FrameWithTruth>);
}

}  // namespace
}  // namespace talon::nodes
