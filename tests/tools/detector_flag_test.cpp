// `--detector colour|dnn:MODEL.onnx` on talon run, test and detect: bad input is exit 2 with
// the reason, before anything flies. (A good model is run by the training_smoke test.)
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
