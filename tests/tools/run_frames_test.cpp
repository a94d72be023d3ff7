// `talon run --trace` keeps camera frames beside the trace (tools/mission/frame_keeper.hpp):
// at the base rate, faster around the approach, each with what perception made of it, within
// the size cap, and none when asked for none; --video draws the same overlay.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>

#include "talon_runner.hpp"
#include "tools/frames/frame_record.hpp"
#include "tools/frames/frame_sidecar.hpp"

namespace talon::tools::test {
namespace {

const std::string kData = std::string(TALON_TOOLS_TEST_DATA) + "/run/";
const std::string kDefaultTree = std::string(TALON_TREES_DIR) + "/mbzirc_single.xml";

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "talon_run_frames_test_" + name;
}

std::vector<nlohmann::json> Records(const std::string& trace_path, const std::string& type) {
  std::ifstream trace(trace_path);
  std::vector<nlohmann::json> records;
  for (std::string line; std::getline(trace, line);) {
    nlohmann::json record = nlohmann::json::parse(line);
    if (record["type"] == type) records.push_back(std::move(record));
  }
  return records;
}

TEST(TalonRunFrames, KeepsFramesWithWhatPerceptionSawBesideTheTrace) {
  // Given a short mission flown with a trace at the default frame rates
  const std::string trace_path = TempPath("trace.jsonl");
  const CommandResult run = Talon("run --tree " + kDefaultTree + " --scenario " + kData +
                                  "one_balloon.xml --trace " + trace_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("frames: "), std::string::npos) << run.output;

  // Then the header names the sidecar, which sits beside the trace
  std::ifstream trace(trace_path);
  std::string line;
  std::getline(trace, line);
  const nlohmann::json header = nlohmann::json::parse(line);
  const std::string sidecar_path = frames::SidecarPathFor(trace_path);
  EXPECT_EQ(header["run"]["frames"]["file"],
            std::filesystem::path(sidecar_path).filename().string());
  EXPECT_EQ(header["run"]["frames"]["format"], "talon-frames");

  // And every frame record's image and depth read back from it as JPEGs
  const std::vector<nlohmann::json> records = Records(trace_path, "frame");
  ASSERT_GT(records.size(), 10u);
  const frames::FrameSidecarReader sidecar(sidecar_path);
  int with_depth = 0, approaching = 0, target_boxed = 0;
  double previous_approach_s = -1.0, widest_approach_gap_s = 0.0;
  for (const nlohmann::json& json : records) {
    const frames::FrameRecord record = frames::FrameRecordFromJson(json, trace_path);
    EXPECT_EQ(record.width_px, 640);
    EXPECT_FALSE(sidecar.Read(record.image, "frame").empty());
    if (record.depth) {
      EXPECT_FALSE(sidecar.Read(*record.depth, "depth").empty());
      ++with_depth;
    }
    if (record.approaching) {
      ++approaching;
      if (previous_approach_s >= 0.0) {
        widest_approach_gap_s = std::max(widest_approach_gap_s, record.t_s - previous_approach_s);
      }
      previous_approach_s = record.t_s;
      if (record.TargetTrack() != nullptr) ++target_boxed;
    }
  }
  EXPECT_GT(with_depth, 0);
  // And while approaching frames come at the engaged rate (8 Hz), with the target's track
  ASSERT_GT(approaching, 4);
  EXPECT_LT(widest_approach_gap_s, 0.2);
  EXPECT_GT(target_boxed, approaching / 2);
}

TEST(TalonRunFrames, StopsAtTheCapAndSaysSoInTheTrace) {
  const std::string trace_path = TempPath("capped.jsonl");
  const CommandResult run = Talon("run --tree " + kDefaultTree + " --scenario " + kData +
                                  "one_balloon.xml --frames-max-mb 0.2 --trace " + trace_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("--frames-max-mb reached"), std::string::npos) << run.output;
  EXPECT_LE(std::filesystem::file_size(frames::SidecarPathFor(trace_path)), 200'000u);
  const std::vector<nlohmann::json> events = Records(trace_path, "event");
  EXPECT_EQ(std::count_if(events.begin(), events.end(),
                          [](const nlohmann::json& e) { return e["kind"] == "frames_capped"; }),
            1);
  EXPECT_FALSE(Records(trace_path, "frame").empty());
}

TEST(TalonRunFrames, NoFramesWhenAskedForNone) {
  const std::string trace_path = TempPath("no_frames.jsonl");
  std::filesystem::remove(frames::SidecarPathFor(trace_path));
  const CommandResult run = Talon("run --tree " + kDefaultTree + " --scenario " + kData +
                                  "one_balloon.xml --frames-hz 0 --trace " + trace_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_FALSE(std::filesystem::exists(frames::SidecarPathFor(trace_path)));
  EXPECT_TRUE(Records(trace_path, "frame").empty());
}

TEST(TalonRunFrames, VideoCarriesTheSameOverlay) {
  // Given a short mission flown with --video
  const std::string video_path = TempPath("forward.mp4");
  const CommandResult run = Talon("run --tree " + kDefaultTree + " --scenario " + kData +
                                  "one_balloon.xml --video " + video_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // Then its frames carry the target's magenta box (nothing else in the arena is magenta)
  cv::VideoCapture video(video_path);
  ASSERT_TRUE(video.isOpened());
  int frames = 0, with_target = 0;
  for (cv::Mat frame; video.read(frame); ++frames) {
    if (frames % 10 != 0) continue;
    cv::Mat magenta;
    cv::inRange(frame, cv::Scalar(180, 0, 180), cv::Scalar(255, 90, 255), magenta);
    with_target += cv::countNonZero(magenta) > 20;
  }
  EXPECT_GT(frames, 100);
  EXPECT_GT(with_target, 2);
}

}  // namespace
}  // namespace talon::tools::test
