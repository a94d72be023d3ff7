#pragma once

#include <opencv2/dnn.hpp>
#include <string>
#include <vector>

#include "perception/detection/detector.hpp"
#include "perception/detection/yolo_decoder.hpp"

namespace talon::perception {

/// Parameters of DnnDetector.
struct DnnDetectorParams {
  /// A Darknet .cfg (with weights_path a .weights file), or an .onnx model.
  std::string model_path;
  std::string weights_path;
  /// Input size, layout, thresholds; layout defaults to kDarknetNormalised for .cfg and
  /// should be kInputPixelsObjectness for most ONNX exports.
  YoloDecodeParams decode;
  /// Darknet models are trained on RGB in [0, 1]: swap channels and scale by 1 / 255.
  bool swap_rb = true;
  double input_scale = 1.0 / 255.0;

  /// Throws std::invalid_argument naming the first bad field.
  void Validate() const;

  /// The parameters of a model made by tools/training/train_detector.py: a 160 x 128 RGB
  /// input in [0, 1], one class, [1, N, 6] rows in input pixels (kInputPixelsObjectness).
  static DnnDetectorParams ForTalonModel(const std::string& onnx_path);
};

/// A balloon detector running a user-trained Tiny YOLOv3 (or any YOLO head in the
/// layouts YoloOutputLayout knows) with OpenCV's dnn module on the CPU: stretch the image
/// to the network input, scale, forward, DecodeYoloOutputs with an explicit NMS threshold.
/// Detections carry no outline; localisation segments their boxes instead.
class DnnDetector final : public Detector {
 public:
  /// Loads the network. Throws std::invalid_argument when a file is missing or OpenCV
  /// cannot read it, with OpenCV's message.
  explicit DnnDetector(DnnDetectorParams params);

  using Detector::Detect;
  std::vector<Detection> Detect(const cv::Mat& image_bgr, const DetectorContext& context) override;

  /// The raw output tensors of the last Detect (for tests and tuning).
  const std::vector<cv::Mat>& last_outputs() const { return outputs_; }

 private:
  DnnDetectorParams params_;
  cv::dnn::Net net_;
  std::vector<std::string> output_names_;
  std::vector<cv::Mat> outputs_;
  cv::Mat blob_;
};

}  // namespace talon::perception
