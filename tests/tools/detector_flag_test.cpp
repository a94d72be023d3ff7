// `--detector colour|dnn:MODEL.onnx` on talon run, test, campaign and detect: bad input is exit
// 2 with the reason, before anything flies. (A good model is run by the training_smoke test.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "talon_runner.hpp"

namespace talon::tools {
namespace {

namespace fs = std::filesystem;

const std::string kTree = std::string(TALON_TREES_DIR) + "/mbzirc_single.xml";
const std::string kScenario = std::string(TALON_SOURCE_DIR) + "/sim/scenarios/mbzirc2020.xml";

std::string GreyImage() {
  const fs::path path = fs::temp_directory_path() / "talon_detector_flag_grey.png";
  cv::imwrite(path.string(), cv::Mat(128, 160, CV_8UC3, cv::Scalar(128, 128, 128)));
  return path.string();
}

std::string NotAModel() {
  const fs::path path = fs::temp_directory_path() / "talon_detector_flag_garbage.onnx";
  std::ofstream(path) << "this is not an ONNX file\n";
  return path.string();
}

void ExpectBadUsage(const std::string& arguments, const std::string& reason) {
  const test::CommandResult run = test::Talon(arguments);
  EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.output;
  EXPECT_NE(run.output.find(reason), std::string::npos) << arguments << "\n" << run.output;
}

TEST(DetectorFlag, AMissingModelIsExitTwoWithItsName) {
  const std::string missing = "dnn:/nonexistent/balloon_yolo.onnx";
  ExpectBadUsage("detect --detector " + missing + " " + GreyImage(),
                 "cannot read model '/nonexistent/balloon_yolo.onnx'");
  ExpectBadUsage("run --tree " + kTree + " --scenario " + kScenario + " --detector " + missing,
                 "cannot read model '/nonexistent/balloon_yolo.onnx'");
  ExpectBadUsage("test " + std::string(TALON_TOOLS_TEST_DATA) + "/test_verb --tree " + kTree +
                     " --detector " + missing,
                 "cannot read model '/nonexistent/balloon_yolo.onnx'");
  const fs::path out = fs::temp_directory_path() / "talon_detector_flag_campaign_missing";
  fs::remove_all(out);
  ExpectBadUsage("campaign --tree " + kTree + " --scenario " + kScenario +
                     " --seeds 1..2 --detector " + missing + " --out " + out.string(),
                 "cannot read model '/nonexistent/balloon_yolo.onnx'");
  EXPECT_FALSE(fs::exists(out / "runs.jsonl"));
}

std::string FirstRow(const fs::path& runs_jsonl) {
  std::ifstream in(runs_jsonl);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string Field(const std::string& row, const std::string& name) {
  const std::string tag = "\"" + name + "\":\"";
  const std::size_t start = row.find(tag);
  if (start == std::string::npos) return "";
  const std::size_t end = row.find('"', start + tag.size());
  return row.substr(start + tag.size(), end - start - tag.size());
}

TEST(DetectorFlag, ACampaignFliesTheModelAndKeysAndRecordsIt) {
  const std::string model = std::string(TALON_SOURCE_DIR) + "/perception/models/balloon_yolo.onnx";
  const std::string scenario = std::string(TALON_TOOLS_TEST_DATA) + "/run/one_balloon.xml";
  const fs::path dir = fs::temp_directory_path() / "talon_detector_flag_campaign";
  fs::remove_all(dir);
  const std::string campaign =
      "campaign --tree " + kTree + " --scenario " + scenario + " --seeds 1..1 --out ";
  const test::CommandResult dnn =
      test::Talon(campaign + (dir / "dnn").string() + " --detector dnn:" + model);
  ASSERT_EQ(dnn.exit_code == 0 || dnn.exit_code == 1, true) << dnn.output;
  const test::CommandResult colour = test::Talon(campaign + (dir / "colour").string());
  ASSERT_EQ(colour.exit_code == 0 || colour.exit_code == 1, true) << colour.output;
  const std::string dnn_row = FirstRow(dir / "dnn" / "runs.jsonl");
  const std::string colour_row = FirstRow(dir / "colour" / "runs.jsonl");
  EXPECT_EQ(Field(dnn_row, "detector"), "dnn:" + model) << dnn_row;
  EXPECT_EQ(Field(colour_row, "detector"), "colour") << colour_row;
  // A rerun with another detector must not skip the runs the first one flew.
  EXPECT_NE(Field(dnn_row, "key"), Field(colour_row, "key"));
  EXPECT_FALSE(Field(dnn_row, "key").empty());
}

TEST(DetectorFlag, AnUnknownKindOrAFileOpenCvCannotReadIsExitTwo) {
  ExpectBadUsage("detect --detector yolo " + GreyImage(), "neither 'colour' nor 'dnn:MODEL.onnx'");
  ExpectBadUsage("detect --detector dnn: " + GreyImage(), "cannot read model");
  ExpectBadUsage("detect --detector dnn:" + NotAModel() + " " + GreyImage(), "OpenCV cannot load");
  ExpectBadUsage(
      "run --tree " + kTree + " --scenario " + kScenario + " --detector dnn:" + NotAModel(),
      "OpenCV cannot load");
}

TEST(DetectorFlag, ColourIsTheDefaultAndStillWorks) {
  const test::CommandResult run = test::Talon("detect --detector colour --json " + GreyImage());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("\"balloons\": []"), std::string::npos) << run.output;
}

TEST(DetectorFlag, TheShippedModelLoadsAndRuns) {
  const std::string model = std::string(TALON_SOURCE_DIR) + "/perception/models/balloon_yolo.onnx";
  const test::CommandResult run =
      test::Talon("detect --detector dnn:" + model + " --json " + GreyImage());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("\"images\""), std::string::npos) << run.output;
}

}  // namespace
}  // namespace talon::tools
