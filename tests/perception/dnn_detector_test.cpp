#include "perception/detection/dnn_detector.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "perception/detection/non_max_suppression.hpp"
#include "perception/detection/yolo_decoder.hpp"

namespace talon::perception {
namespace {

// A Tiny-YOLO-shaped network small enough to write by hand: one 1x1 convolution giving
// 3 anchors x (5 + 1 class) channels, then a yolo layer. Weights are random but seeded.
struct TinyDarknet {
  std::string cfg_path;
  std::string weights_path;
};

TinyDarknet WriteTinyDarknet(const std::string& stem, std::uint64_t seed) {
  TinyDarknet files{::testing::TempDir() + stem + ".cfg", ::testing::TempDir() + stem + ".weights"};
  std::ofstream(files.cfg_path) << R"([net]
width=32
height=32
channels=3

[convolutional]
filters=18
size=1
stride=1
pad=0
activation=linear

[yolo]
mask=0,1,2
anchors=4,4, 8,8, 16,16
classes=1
num=3
)";
  std::ofstream weights(files.weights_path, std::ios::binary);
  // Darknet header: major, minor, revision (int32), images seen (int64 from version 0.2).
  const std::int32_t version[3] = {0, 2, 0};
  const std::int64_t seen = 0;
  weights.write(reinterpret_cast<const char*>(version), sizeof(version));
  weights.write(reinterpret_cast<const char*>(&seen), sizeof(seen));
  // Convolution without batch norm: 18 biases, then 18 x 3 x 1 x 1 weights.
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> value(0.0f, 0.5f);
  for (int i = 0; i < 18 + 18 * 3; ++i) {
    const float v = value(rng);
    weights.write(reinterpret_cast<const char*>(&v), sizeof(v));
  }
  return files;
}

TEST(DnnDetector, LoadsADarknetCfgWithRandomWeightsAndRunsInference) {
  const TinyDarknet files = WriteTinyDarknet("talon_tiny_yolo", 11);
  DnnDetectorParams params;
  params.model_path = files.cfg_path;
  params.weights_path = files.weights_path;
  params.decode.input_width_px = 32;
  params.decode.input_height_px = 32;
  params.decode.score_threshold = 0.0;
  params.decode.nms_iou_threshold = 0.45;
  DnnDetector detector(params);
  cv::Mat image(48, 64, CV_8UC3);
  cv::randu(image, 0, 255);
  const auto detections = detector.Detect(image);
  // One output: 32 x 32 cells x 3 anchors rows of [cx, cy, w, h, objectness, class].
  ASSERT_EQ(detector.last_outputs().size(), 1u);
  const cv::Mat& output = detector.last_outputs()[0];
  EXPECT_EQ(output.rows, 32 * 32 * 3);
  EXPECT_EQ(output.cols, 6);
  for (int r = 0; r < output.rows; ++r) {
    const float* row = output.ptr<float>(r);
    // Normalised box and probabilities; OpenCV's layer puts objectness x class in column 5.
    ASSERT_GE(row[4], 0.0f);
    ASSERT_LE(row[4], 1.0f);
    ASSERT_LE(row[5], row[4] + 1e-6f);
  }
  // Threshold 0 keeps everything NMS lets through, all inside the image.
  EXPECT_FALSE(detections.empty());
  for (const auto& detection : detections) {
    EXPECT_GE(detection.box_px.x, 0.0);
    EXPECT_LE(detection.box_px.br().x, 64.0);
    EXPECT_LE(detection.box_px.br().y, 48.0);
    EXPECT_TRUE(detection.outline_px.empty());
  }
  // The same seed and image give the same result (no hidden randomness).
  DnnDetector again(params);
  EXPECT_EQ(again.Detect(image).size(), detections.size());
}

// Just enough protobuf to write an ONNX model by hand.
std::string Varint(std::uint64_t value) {
  std::string out;
  do {
    const auto byte = static_cast<char>((value & 0x7f) | (value > 0x7f ? 0x80 : 0));
    out.push_back(byte);
    value >>= 7;
  } while (value != 0);
  return out;
}
std::string IntField(int field, std::int64_t value) {
  return Varint(static_cast<std::uint64_t>(field) << 3) + Varint(static_cast<std::uint64_t>(value));
}
std::string BytesField(int field, const std::string& payload) {
  return Varint((static_cast<std::uint64_t>(field) << 3) | 2) + Varint(payload.size()) + payload;
}
template <typename T>
std::string Tensor(const std::string& name, const std::vector<std::int64_t>& dims,
                   const std::vector<T>& values, int data_type) {
  std::string tensor;
  for (std::int64_t d : dims)
    tensor += IntField(1, d);
  tensor += IntField(2, data_type);  // 1 FLOAT, 7 INT64
  tensor += BytesField(8, name);
  tensor += BytesField(
      9, std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)));
  return tensor;
}
std::string ValueInfo(const std::string& name, const std::vector<std::int64_t>& dims) {
  std::string shape;
  for (std::int64_t d : dims)
    shape += BytesField(1, IntField(1, d));
  const std::string tensor_type = IntField(1, 1) + BytesField(2, shape);
  return BytesField(1, name) + BytesField(2, BytesField(1, tensor_type));
}
std::string Node(const std::vector<std::string>& inputs, const std::string& output,
                 const std::string& op_type, const std::string& attributes = "") {
  std::string node;
  for (const auto& input : inputs)
    node += BytesField(1, input);
  node += BytesField(2, output) + BytesField(3, output) + BytesField(4, op_type) + attributes;
  return node;
}

// images [1, 3, 8, 8] -> 1x1 Conv to 6 channels -> Reshape [1, 6, 64] -> Transpose
// [1, 64, 6] -> Sigmoid: rows of [cx, cy, w, h, objectness, class], as an exported head.
std::string WriteTinyOnnx(const std::string& stem, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> value(0.0f, 0.5f);
  std::vector<float> weights(6 * 3), biases(6);
  for (float& w : weights)
    w = value(rng);
  for (float& b : biases)
    b = value(rng);
  const std::string perm =
      BytesField(1, "perm") + IntField(20, 7) + IntField(8, 0) + IntField(8, 2) + IntField(8, 1);
  std::string graph;
  const std::string kernel =
      BytesField(1, "kernel_shape") + IntField(20, 7) + IntField(8, 1) + IntField(8, 1);
  graph += BytesField(1, Node({"images", "W", "B"}, "conv", "Conv", BytesField(5, kernel)));
  graph += BytesField(1, Node({"conv", "shape"}, "flat", "Reshape"));
  graph += BytesField(1, Node({"flat"}, "rows", "Transpose", BytesField(5, perm)));
  graph += BytesField(1, Node({"rows"}, "output", "Sigmoid"));
  graph += BytesField(2, "tiny_head");
  graph += BytesField(5, Tensor("W", {6, 3, 1, 1}, weights, 1));
  graph += BytesField(5, Tensor("B", {6}, biases, 1));
  graph += BytesField(5, Tensor("shape", {3}, std::vector<std::int64_t>{1, 6, 64}, 7));
  graph += BytesField(11, ValueInfo("images", {1, 3, 8, 8}));
  graph += BytesField(12, ValueInfo("output", {1, 64, 6}));
  const std::string model = IntField(1, 7) + BytesField(2, "talon-test") + BytesField(7, graph) +
                            BytesField(8, BytesField(1, "") + IntField(2, 11));
  const std::string path = ::testing::TempDir() + stem + ".onnx";
  std::ofstream(path, std::ios::binary) << model;
  return path;
}

TEST(DnnDetector, LoadsAnOnnxModelAndDecodesItsThreeDimensionalOutput) {
  DnnDetectorParams params;
  params.model_path = WriteTinyOnnx("talon_tiny_head", 5);
  params.decode.layout = YoloOutputLayout::kInputPixelsObjectness;
  params.decode.input_width_px = 8;
  params.decode.input_height_px = 8;
  params.decode.score_threshold = 0.0;
  DnnDetector detector(params);
  cv::Mat image(16, 16, CV_8UC3);
  cv::randu(image, 0, 255);
  const auto detections = detector.Detect(image);
  ASSERT_EQ(detector.last_outputs().size(), 1u);
  const cv::Mat& output = detector.last_outputs()[0];
  ASSERT_EQ(output.dims, 3);
  EXPECT_EQ(output.size[1], 64);
  EXPECT_EQ(output.size[2], 6);
  // Every row decodes (threshold 0); NMS then merges overlapping ones.
  EXPECT_FALSE(detections.empty());
  for (const auto& detection : detections) {
    EXPECT_GT(detection.score, 0.0);
    EXPECT_LE(detection.score, 1.0);
  }
}

TEST(DnnDetector, ReportsMissingOrBadFilesClearly) {
  DnnDetectorParams params;
  EXPECT_THROW(DnnDetector{params}, std::invalid_argument);
  params.model_path = "/nonexistent/model.cfg";
  params.weights_path = "/nonexistent/model.weights";
  try {
    DnnDetector detector(params);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/model.cfg"), std::string::npos);
  }
  params.model_path = "model.txt";
  EXPECT_THROW(DnnDetector{params}, std::invalid_argument);
  const std::string garbage = ::testing::TempDir() + "talon_garbage.cfg";
  std::ofstream(garbage) << "this is not a darknet cfg\n";
  params.model_path = garbage;
  params.weights_path = garbage;
  EXPECT_THROW(DnnDetector{params}, std::invalid_argument);
}

TEST(DecodeYoloOutputs, DecodesDarknetRowsIntoImagePixels) {
  // Rows [cx, cy, w, h, objectness, class0, class1], normalised, classes x objectness.
  cv::Mat rows =
      (cv::Mat_<float>(4, 7) << 0.50f, 0.50f, 0.10f, 0.20f, 0.90f, 0.85f, 0.05f,  // class 0, kept
       0.52f, 0.50f, 0.10f, 0.20f, 0.80f, 0.70f, 0.00f,   // overlaps the first: suppressed
       0.20f, 0.30f, 0.05f, 0.05f, 0.95f, 0.10f, 0.90f,   // class 1, kept
       0.80f, 0.80f, 0.10f, 0.10f, 0.40f, 0.30f, 0.10f);  // below threshold
  YoloDecodeParams params;
  params.score_threshold = 0.5;
  params.nms_iou_threshold = 0.45;
  const auto detections = DecodeYoloOutputs({rows}, params, cv::Size(640, 480));
  ASSERT_EQ(detections.size(), 2u);
  EXPECT_EQ(detections[0].class_id, 1);
  EXPECT_NEAR(detections[0].score, 0.90, 1e-6);
  EXPECT_NEAR(detections[0].box_px.x, 0.20 * 640 - 0.5 * 0.05 * 640, 1e-3);
  EXPECT_NEAR(detections[0].box_px.height, 0.05 * 480, 1e-3);
  EXPECT_EQ(detections[1].class_id, 0);
  EXPECT_NEAR(detections[1].box_px.width, 64.0, 1e-3);
  EXPECT_NEAR(detections[1].box_px.y, 240 - 48, 1e-3);
}

TEST(DecodeYoloOutputs, DecodesOnnxStyleRowsAndMultipliesObjectness) {
  // [1, N, 6] in input pixels of a 320 x 320 network; image 640 x 480.
  const int sizes[3] = {1, 2, 6};
  cv::Mat tensor(3, sizes, CV_32F);
  float* data = tensor.ptr<float>();
  const float rows[12] = {160, 160, 32, 32, 0.9f, 0.9f,   // 0.81: kept
                          100, 100, 20, 20, 0.6f, 0.7f};  // 0.42: dropped
  std::copy(rows, rows + 12, data);
  YoloDecodeParams params;
  params.layout = YoloOutputLayout::kInputPixelsObjectness;
  params.input_width_px = 320;
  params.input_height_px = 320;
  params.score_threshold = 0.5;
  const auto detections = DecodeYoloOutputs({tensor}, params, cv::Size(640, 480));
  ASSERT_EQ(detections.size(), 1u);
  EXPECT_NEAR(detections[0].score, 0.81, 1e-6);
  EXPECT_NEAR(detections[0].box_px.x, (160 - 16) * 2.0, 1e-3);
  EXPECT_NEAR(detections[0].box_px.y, (160 - 16) * 1.5, 1e-3);
  EXPECT_NEAR(detections[0].box_px.width, 64.0, 1e-3);
}

TEST(DecodeYoloOutputs, RejectsTensorsOfTheWrongShape) {
  YoloDecodeParams params;
  EXPECT_THROW(DecodeYoloOutputs({cv::Mat(3, 4, CV_32F, cv::Scalar(0))}, params, {640, 480}),
               std::invalid_argument);
  EXPECT_THROW(DecodeYoloOutputs({cv::Mat(3, 7, CV_64F, cv::Scalar(0))}, params, {640, 480}),
               std::invalid_argument);
  params.nms_iou_threshold = 1.5;
  EXPECT_THROW(DecodeYoloOutputs({}, params, {640, 480}), std::invalid_argument);
}

TEST(NonMaxSuppression, KeepsBestOfOverlappingSameClassBoxesOnly) {
  auto make = [](double x, double score, int class_id) {
    Detection d;
    d.box_px = cv::Rect2d(x, 0, 10, 10);
    d.score = score;
    d.class_id = class_id;
    return d;
  };
  // IoU of boxes offset by 2 px: 80 / 120 = 0.667; by 6 px: 40 / 160 = 0.25.
  const auto kept =
      NonMaxSuppression({make(0, 0.5, 0), make(2, 0.9, 0), make(6, 0.8, 0), make(2, 0.7, 1)}, 0.5);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_DOUBLE_EQ(kept[0].score, 0.9);
  EXPECT_DOUBLE_EQ(kept[1].score, 0.8);
  EXPECT_DOUBLE_EQ(kept[2].score, 0.7);
  EXPECT_EQ(NonMaxSuppression({make(0, 0.5, 0), make(6, 0.8, 0)}, 0.2).size(), 1u);
  EXPECT_THROW(NonMaxSuppression({}, -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace talon::perception
