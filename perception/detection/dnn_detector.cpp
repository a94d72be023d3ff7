#include "perception/detection/dnn_detector.hpp"

#include <fstream>
#include <stdexcept>

namespace talon::perception {
namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void RequireReadable(const std::string& path, const char* what) {
  if (!std::ifstream(path).good()) {
    throw std::invalid_argument(std::string("DnnDetector: cannot read ") + what + " '" + path +
                                "'");
  }
}

}  // namespace

void DnnDetectorParams::Validate() const {
  decode.Validate();
  if (model_path.empty()) {
    throw std::invalid_argument("DnnDetectorParams: model_path is empty (a .cfg or .onnx file)");
  }
  if (!EndsWith(model_path, ".cfg") && !EndsWith(model_path, ".onnx")) {
    throw std::invalid_argument("DnnDetectorParams: model_path '" + model_path +
                                "' must end in .cfg (Darknet, with weights_path) or .onnx");
  }
  if (EndsWith(model_path, ".cfg") && weights_path.empty()) {
    throw std::invalid_argument("DnnDetectorParams: a Darknet .cfg needs weights_path");
  }
  if (!(input_scale > 0)) throw std::invalid_argument("DnnDetectorParams: input_scale must be > 0");
}

DnnDetectorParams DnnDetectorParams::ForTalonModel(const std::string& onnx_path) {
  DnnDetectorParams params;
  params.model_path = onnx_path;
  params.decode.layout = YoloOutputLayout::kInputPixelsObjectness;
  params.decode.input_width_px = 160;
  params.decode.input_height_px = 128;
  params.decode.score_threshold = 0.4;
  params.decode.nms_iou_threshold = 0.45;
  return params;
}

DnnDetector::DnnDetector(DnnDetectorParams params) : params_(std::move(params)) {
  params_.Validate();
  RequireReadable(params_.model_path, "model");
  try {
    if (EndsWith(params_.model_path, ".cfg")) {
      RequireReadable(params_.weights_path, "weights");
      net_ = cv::dnn::readNetFromDarknet(params_.model_path, params_.weights_path);
    } else {
      net_ = cv::dnn::readNetFromONNX(params_.model_path);
    }
  } catch (const cv::Exception& error) {
    throw std::invalid_argument("DnnDetector: OpenCV cannot load '" + params_.model_path +
                                "': " + error.msg);
  }
  if (net_.empty()) {
    throw std::invalid_argument("DnnDetector: '" + params_.model_path + "' gave an empty network");
  }
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  output_names_ = net_.getUnconnectedOutLayersNames();
}

std::vector<Detection> DnnDetector::Detect(const cv::Mat& image_bgr, const DetectorContext&) {
  RequireBgrImage(image_bgr, "DnnDetector::Detect");
  const cv::Size input(params_.decode.input_width_px, params_.decode.input_height_px);
  cv::dnn::blobFromImage(image_bgr, blob_, params_.input_scale, input, cv::Scalar(),
                         params_.swap_rb, false);
  net_.setInput(blob_);
  try {
    net_.forward(outputs_, output_names_);
  } catch (const cv::Exception& error) {
    throw std::invalid_argument("DnnDetector: forward pass failed: " + error.msg);
  }
  return DecodeYoloOutputs(outputs_, params_.decode, image_bgr.size());
}

}  // namespace talon::perception
