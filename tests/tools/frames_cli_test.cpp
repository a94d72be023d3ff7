// The kept frames from the command line: `talon trace frames` writes the annotated frame
// nearest a time, `talon view --tty --at` says what was seen in it, `talon view` embeds them;
// a missing or damaged sidecar is an error naming the file (the page says so instead).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "talon_runner.hpp"

namespace talon::tools::test {
namespace {

namespace fs = std::filesystem;

const std::string kDefaultTree = std::string(TALON_TREES_DIR) + "/mbzirc_single.xml";
const std::string kScenario = std::string(TALON_TOOLS_TEST_DATA) + "/run/one_balloon.xml";

// Per process: CTest runs each test in a process of its own, two at once, each flying the
// suite's mission into its own folder.
fs::path Dir(const std::string& name) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("talon_frames_cli_" + std::to_string(getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

// One short mission for every test: its trace and sidecar in Dir("mission").
class FramesCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const CommandResult run = Talon("run --tree " + kDefaultTree + " --scenario " + kScenario +
                                    " --trace " + Trace().string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  static fs::path Trace() { return Dir("mission") / "trace.jsonl"; }
  // A copy of the trace in its own folder, with `sidecar` (empty: none) beside it.
  static fs::path CopyWith(const std::string& name, const std::string& sidecar) {
    const fs::path dir = Dir(name);
    fs::copy_file(Trace(), dir / "trace.jsonl", fs::copy_options::overwrite_existing);
    fs::remove(dir / "trace.frames.bin");
    if (!sidecar.empty()) std::ofstream(dir / "trace.frames.bin", std::ios::binary) << sidecar;
    return dir / "trace.jsonl";
  }
  static std::string Sidecar() {
    std::ifstream in(Dir("mission") / "trace.frames.bin", std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
  }
};

TEST_F(FramesCli, TraceFramesWritesTheAnnotatedFrameNearestTheTime) {
  const fs::path png = Dir("mission") / "frame.png";
  const CommandResult run =
      Talon("trace frames " + Trace().string() + " --at 20 -o " + png.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("nearest frame t="), std::string::npos) << run.output;
  const cv::Mat image = cv::imread(png.string());
  EXPECT_EQ(image.cols, 640);
  EXPECT_EQ(image.rows, 480);
}

TEST_F(FramesCli, ViewTtyAtSaysWhichFrameIsNearestAndWhatWasInIt) {
  const CommandResult run = Talon("view --tty " + Trace().string() + " --at 20");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("nearest frame t=2"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("detection(s)"), std::string::npos) << run.output;
}

TEST_F(FramesCli, MissingSidecarIsAnErrorNamingItAndThePageSaysSo) {
  const fs::path trace = CopyWith("missing", "");
  const std::string sidecar = (trace.parent_path() / "trace.frames.bin").string();
  const CommandResult frames =
      Talon("trace frames " + trace.string() + " --at 20 -o " + Dir("missing").string() + "/f.png");
  EXPECT_EQ(frames.exit_code, 1);
  EXPECT_NE(frames.output.find("cannot read the frames file '" + sidecar + "'"), std::string::npos)
      << frames.output;
  const CommandResult tty = Talon("view --tty " + trace.string() + " --at 20");
  EXPECT_NE(tty.exit_code, 0);
  EXPECT_NE(tty.output.find(sidecar), std::string::npos) << tty.output;
  // The page is still written; its camera panel says what is wrong.
  const std::string page = Dir("missing").string() + "/view.html";
  const CommandResult view = Talon("view " + trace.string() + " -o " + page);
  EXPECT_EQ(view.exit_code, 0) << view.output;
  EXPECT_NE(view.output.find("warning: cannot read the frames file"), std::string::npos);
  std::ifstream in(page);
  std::ostringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find("\"error\":\"cannot read the frames file"), std::string::npos);
}

TEST_F(FramesCli, TruncatedSidecarIsAnErrorNamingIt) {
  const std::string whole = Sidecar();
  const fs::path trace = CopyWith("truncated", whole.substr(0, whole.size() / 3));
  const CommandResult run = Talon("trace frames " + trace.string() + " --at 1000 -o " +
                                  Dir("truncated").string() + "/f.png");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("truncated"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find((trace.parent_path() / "trace.frames.bin").string()), std::string::npos)
      << run.output;
}

TEST_F(FramesCli, FramesDirWritesTheJpegsBesideASmallPage) {
  const fs::path dir = Dir("frames_dir");
  fs::remove_all(dir / "frames");
  const CommandResult view =
      Talon("view " + Trace().string() + " -o " + (dir / "view.html").string() + " --frames-dir " +
            (dir / "frames").string());
  ASSERT_EQ(view.exit_code, 0) << view.output;
  EXPECT_TRUE(fs::exists(dir / "frames" / "0.jpg"));
  EXPECT_FALSE(cv::imread((dir / "frames" / "0.jpg").string()).empty());
  std::ifstream in(dir / "view.html");
  std::ostringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find(R"("images_dir":"frames")"), std::string::npos);
  EXPECT_EQ(html.str().find("data:image/jpeg"), std::string::npos);  // none embedded
  EXPECT_NE(html.str().find("img-src data: file:"), std::string::npos);
  const CommandResult tty =
      Talon("view --tty " + Trace().string() + " --frames-dir " + (dir / "x").string());
  EXPECT_EQ(tty.exit_code, 2);
}

TEST_F(FramesCli, ATraceWithoutFramesSaysSo) {
  const CommandResult run =
      Talon("trace frames " + std::string(TALON_VIEWER_FIXTURES) +
            "/two_uav_mission.jsonl --at 1 -o " + Dir("none").string() + "/f.png");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("keeps no camera frames"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace talon::tools::test
