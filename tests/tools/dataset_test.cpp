// `talon dataset` (tools/dataset/): labels against the rendered pixels and the projection,
// negatives, reproducibility, resuming, and the verb's bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>

#include "talon_runner.hpp"
#include "tools/dataset/dataset_evaluation.hpp"
#include "tools/dataset/dataset_sample.hpp"
#include "tools/dataset/dataset_writer.hpp"

namespace talon::tools {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("talon_dataset_test_" + name);
  fs::remove_all(dir);
  return dir;
}

DatasetParams SmallParams() {
  DatasetParams params;
  params.seed = 11;
  params.count = 12;
  params.width_px = 160;
  params.height_px = 128;
  return params;
}

TEST(SphereBox, OnAxisBallSpansTheClosedFormWidth) {
  // A ball of diameter D at range R through an ideal pinhole spans 2 f tan(asin(D / 2R)).
  const perception::PinholeCamera camera(
      perception::CameraIntrinsics::FromHorizontalFov(640, 480, std::numbers::pi / 2));
  const double f = camera.intrinsics().fx_px;
  for (const double range_m : {2.0, 5.0, 20.0}) {
    const cv::Rect2d box = SphereBox_px(camera, {0, 0, range_m}, 0.225);
    const double expected = 2 * f * std::tan(std::asin(0.225 / range_m));
    EXPECT_NEAR(box.width, expected, 1e-3 * expected) << range_m;
    EXPECT_NEAR(box.height, expected, 1e-3 * expected) << range_m;
    EXPECT_NEAR(box.x + 0.5 * box.width, camera.intrinsics().cx_px, 1e-6);
  }
}

// Renders the sample twice, the second time with one balloon's colour swapped for a far
// one: the pixels that change are that balloon's, and must fill its label's box.
cv::Rect BalloonPixels(DatasetSample sample, int balloon_index) {
  const cv::Mat original = RenderDatasetSample(sample);
  sim::Colour& colour = sample.scene.balloons[balloon_index].colour;
  colour = colour.r + colour.g + colour.b > 380 ? sim::Colour{0, 0, 0} : sim::Colour{255, 255, 255};
  const cv::Mat swapped = RenderDatasetSample(sample);
  cv::Mat diff;
  cv::absdiff(original, swapped, diff);
  cv::Mat channels[3];
  cv::split(diff, channels);
  cv::Mat changed = cv::max(cv::max(channels[0], channels[1]), channels[2]) > 10;
  return cv::boundingRect(changed);
}

TEST(DatasetSample, EachLabelBoxIsWhereItsBalloonIsDrawn) {
  DatasetParams params = SmallParams();
  params.width_px = 320;
  params.height_px = 240;
  params.max_rotation_rad_s = 0.0;  // blur would smear the edges the test measures
  int checked = 0;
  for (int i = 0; i < 40 && checked < 12; ++i) {
    const DatasetSample sample = DrawDatasetSample(params, i);
    for (const DatasetLabel& label : sample.labels) {
      if (label.box_px.width < 8) continue;
      const cv::Rect pixels = BalloonPixels(sample, label.balloon_index);
      // Pixel edges: a pixel centred on u covers [u - 0.5, u + 0.5].
      const double tolerance_px = 1.5 + 0.05 * label.box_px.width;
      const cv::Rect2d& b = label.box_px;
      EXPECT_NEAR(pixels.x - 0.5, b.x, tolerance_px) << "image " << i;
      EXPECT_NEAR(pixels.y - 0.5, b.y, tolerance_px) << "image " << i;
      EXPECT_NEAR(pixels.x + pixels.width - 0.5, b.x + b.width, tolerance_px) << "image " << i;
      EXPECT_NEAR(pixels.y + pixels.height - 0.5, b.y + b.height, tolerance_px) << "image " << i;
      ++checked;
    }
  }
  EXPECT_GE(checked, 6);
}

TEST(DatasetSample, NegativesHoldNoBalloonAndPositivesAtLeastOne) {
  const DatasetParams params = SmallParams();
  int negatives = 0;
  for (int i = 0; i < 40; ++i) {
    const DatasetSample sample = DrawDatasetSample(params, i);
    if (sample.negative) {
      ++negatives;
      EXPECT_TRUE(sample.scene.balloons.empty()) << i;
    } else {
      EXPECT_FALSE(sample.labels.empty()) << i;
      EXPECT_EQ(sample.labels.size(), sample.scene.balloons.size()) << i;
    }
  }
  EXPECT_GE(negatives, 10);  // at least a quarter
}

TEST(WriteDataset, WritesYoloCocoAndManifestWithEmptyNegativeLabels) {
  const fs::path dir = FreshDir("layout");
  const DatasetParams params = SmallParams();
  std::ostringstream progress;
  const DatasetWriteStats stats = WriteDataset(params, dir.string(), "talon dataset ...", progress);
  EXPECT_EQ(stats.rendered, params.count);
  EXPECT_GE(stats.negatives, 3);
  int lines = 0;
  for (int i = 0; i < params.count; ++i) {
    char stem[16];
    std::snprintf(stem, sizeof stem, "%06d", i);
    ASSERT_TRUE(fs::exists(dir / "images" / (std::string(stem) + ".png")));
    const std::string labels = ReadAll(dir / "labels" / (std::string(stem) + ".txt"));
    if (i % 10 < params.negative_tenths) {
      EXPECT_TRUE(labels.empty()) << i;
    }
    std::istringstream in(labels);
    int cls = 0;
    double cx = 0, cy = 0, w = 0, h = 0;
    while (in >> cls >> cx >> cy >> w >> h) {
      ++lines;
      EXPECT_EQ(cls, 0);
      for (double v : {cx, cy, w, h}) {
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 1.0);
      }
    }
  }
  EXPECT_EQ(lines, stats.boxes);
  const auto coco = nlohmann::json::parse(ReadAll(dir / "annotations.json"));
  EXPECT_EQ(coco["images"].size(), static_cast<std::size_t>(params.count));
  EXPECT_EQ(coco["annotations"].size(), static_cast<std::size_t>(stats.boxes));
  const auto manifest = nlohmann::json::parse(ReadAll(dir / "manifest.json"));
  EXPECT_EQ(manifest["params"]["seed"], params.seed);
  EXPECT_NE(progress.str().find("images/s"), std::string::npos);
}

TEST(WriteDataset, SameSeedSameFilesAndResumeRendersOnlyWhatIsMissing) {
  const fs::path a = FreshDir("a");
  const fs::path b = FreshDir("b");
  DatasetParams params = SmallParams();
  params.count = 6;
  std::ostringstream progress;
  WriteDataset(params, a.string(), "", progress);
  WriteDataset(params, b.string(), "", progress);
  for (const char* file : {"images/000004.png", "labels/000004.txt", "annotations.json"}) {
    EXPECT_EQ(ReadAll(a / file), ReadAll(b / file)) << file;
  }
  const std::string before = ReadAll(a / "images/000004.png");
  fs::remove(a / "labels/000004.txt");
  const DatasetWriteStats resumed = WriteDataset(params, a.string(), "", progress);
  EXPECT_EQ(resumed.rendered, 1);
  EXPECT_EQ(resumed.skipped, 5);
  EXPECT_EQ(ReadAll(a / "images/000004.png"), before);

  DatasetParams other = params;
  other.seed = 12;
  EXPECT_THROW(WriteDataset(other, a.string(), "", progress), std::invalid_argument);
  const fs::path c = FreshDir("c");
  WriteDataset(other, c.string(), "", progress);
  EXPECT_NE(ReadAll(a / "images/000004.png"), ReadAll(c / "images/000004.png"));
}

// Reports, image after image, the boxes the data set's draw put there: a perfect detector.
class OracleDetector final : public perception::Detector {
 public:
  explicit OracleDetector(DatasetParams params) : params_(params) {}
  using Detector::Detect;
  std::vector<perception::Detection> Detect(const cv::Mat&,
                                            const perception::DetectorContext&) override {
    std::vector<perception::Detection> out;
    for (const DatasetLabel& label : DrawDatasetSample(params_, next_++).labels) {
      perception::Detection d;
      d.box_px = label.box_px;
      d.score = 0.9;
      out.push_back(d);
    }
    return out;
  }

 private:
  DatasetParams params_;
  int next_ = 0;
};

class BlindDetector final : public perception::Detector {
 public:
  using Detector::Detect;
  std::vector<perception::Detection> Detect(const cv::Mat&,
                                            const perception::DetectorContext&) override {
    return {};
  }
};

TEST(EvaluateOnDataset, APerfectDetectorScoresOneAndABlindOneRecallsNothing) {
  const fs::path dir = FreshDir("evaluate");
  const DatasetParams params = SmallParams();
  std::ostringstream progress;
  const DatasetWriteStats stats = WriteDataset(params, dir.string(), "", progress);
  OracleDetector oracle(params);
  const DatasetEvaluation perfect = EvaluateOnDataset(oracle, dir.string(), 0.5, 0.5);
  EXPECT_EQ(perfect.images, params.count);
  EXPECT_EQ(perfect.truth_boxes, stats.boxes);
  EXPECT_DOUBLE_EQ(perfect.metrics.precision, 1.0);
  EXPECT_DOUBLE_EQ(perfect.metrics.recall, 1.0);
  EXPECT_DOUBLE_EQ(perfect.metrics.mean_average_precision, 1.0);
  for (const auto& [colour, recall] : perfect.recall_by_colour)
    EXPECT_DOUBLE_EQ(recall, 1.0);
  BlindDetector blind;
  const DatasetEvaluation none = EvaluateOnDataset(blind, dir.string(), 0.5, 0.5);
  EXPECT_EQ(none.metrics.false_negatives, stats.boxes);
  EXPECT_DOUBLE_EQ(none.metrics.recall, 0.0);
  EXPECT_THROW(EvaluateOnDataset(blind, (dir / "nothing").string(), 0.5, 0.5),
               std::invalid_argument);
}

TEST(DatasetVerb, BadArgumentsExitTwoWithAReason) {
  const fs::path dir = FreshDir("verb");
  auto run = test::Talon("dataset --out " + dir.string() + " --count 0");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("--count"), std::string::npos) << run.output;
  run = test::Talon("dataset --out " + dir.string() + " --count 3 --size 160by128");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("WIDTHxHEIGHT"), std::string::npos) << run.output;
  run = test::Talon("dataset --count 3");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  run = test::Talon("dataset --out " + dir.string() + " --count 3 --size 96x64 --seed 5");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("3 images"), std::string::npos) << run.output;
  run = test::Talon("dataset --out " + dir.string() + " --count 3 --size 96x64 --seed 6");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("other parameters"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace talon::tools
