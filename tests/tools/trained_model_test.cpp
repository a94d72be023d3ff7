// A model made by tools/training/train_detector.py, loaded and run by DnnDetector as the
// mission runs it. Run by train_smoke_test.sh (which trains the model first) with
// TALON_ONNX_MODEL and TALON_DATASET_DIR set; not registered on its own.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "perception/detection/dnn_detector.hpp"

namespace talon::perception {
namespace {

std::string Env(const char* name) {
  const char* value = std::getenv(name);
  return value == nullptr ? "" : value;
}

TEST(TrainedModel, LoadsRunsAndDecodesAsDnnDetectorExpects) {
  const std::string model = Env("TALON_ONNX_MODEL");
  const std::string data = Env("TALON_DATASET_DIR");
  ASSERT_FALSE(model.empty() || data.empty()) << "set TALON_ONNX_MODEL and TALON_DATASET_DIR";
  DnnDetector detector(DnnDetectorParams::ForTalonModel(model));
  int images = 0;
  double seconds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(data + "/images")) {
    const cv::Mat image = cv::imread(entry.path().string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty()) << entry.path();
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Detection> detections = detector.Detect(image);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++images;
    // The exported head: one row per cell of the 20 x 16 grid, [cx, cy, w, h, obj, class].
    ASSERT_EQ(detector.last_outputs().size(), 1u);
    const cv::Mat& out = detector.last_outputs()[0];
    ASSERT_EQ(out.dims, 3);
    EXPECT_EQ(out.size[1], 320);
    EXPECT_EQ(out.size[2], 6);
    for (int r = 0; r < out.size[1]; ++r) {
      const float* row = out.ptr<float>(0) + 6 * r;
      EXPECT_GE(row[4], 0.0f);  // sigmoids: in [0, 1]
      EXPECT_LE(row[4], 1.0f);
      EXPECT_GE(row[2], 0.0f);  // (2 sigmoid)^2 anchors: never negative
    }
    for (const Detection& d : detections) {
      EXPECT_GE(d.box_px.x, 0.0);
      EXPECT_LE(d.box_px.x + d.box_px.width, image.cols + 1e-6);
      EXPECT_TRUE(d.outline_px.empty());
    }
  }
  ASSERT_GT(images, 0);
  std::printf("DnnDetector: %d images, %.2f ms/frame\n", images, 1e3 * seconds / images);
}

TEST(TrainedModel, OpenCvComputesWhatPyTorchComputed) {
  // train_detector.py wrote an input-sized image and PyTorch's output rows for it.
  const std::string model = Env("TALON_ONNX_MODEL");
  ASSERT_FALSE(model.empty()) << "set TALON_ONNX_MODEL";
  const cv::Mat image = cv::imread(model + ".probe.png", cv::IMREAD_COLOR);
  ASSERT_EQ(image.cols, 160);
  ASSERT_EQ(image.rows, 128);
  std::ifstream rows(model + ".probe.txt");
  std::vector<float> expected{std::istream_iterator<float>(rows), std::istream_iterator<float>()};
  ASSERT_EQ(expected.size(), 320u * 6u);
  DnnDetector detector(DnnDetectorParams::ForTalonModel(model));
  detector.Detect(image);
  const float* got = detector.last_outputs()[0].ptr<float>(0);
  double worst = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    // Box columns are in pixels (up to 160), the others in [0, 1].
    const double scale = (i % 6) < 4 ? 1.0 + std::abs(expected[i]) : 1.0;
    worst = std::max(worst, std::abs(got[i] - expected[i]) / scale);
  }
  EXPECT_LT(worst, 2e-3);
}

}  // namespace
}  // namespace talon::perception
