#include "perception/detection/yolo_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "perception/detection/non_max_suppression.hpp"

namespace talon::perception {

void YoloDecodeParams::Validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("YoloDecodeParams: " + what);
  };
  if (input_width_px <= 0 || input_height_px <= 0) fail("input size must be positive");
  if (!(score_threshold >= 0 && score_threshold <= 1)) fail("score_threshold must be in [0, 1]");
  if (!(nms_iou_threshold >= 0 && nms_iou_threshold <= 1)) {
    fail("nms_iou_threshold must be in [0, 1]");
  }
}

std::vector<Detection> DecodeYoloOutputs(const std::vector<cv::Mat>& outputs,
                                         const YoloDecodeParams& params,
                                         const cv::Size& image_size) {
  params.Validate();
  if (image_size.width <= 0 || image_size.height <= 0) {
    throw std::invalid_argument("DecodeYoloOutputs: image size must be positive");
  }
  const bool normalised = params.layout == YoloOutputLayout::kDarknetNormalised;
  const double scale_x =
      normalised ? image_size.width : double(image_size.width) / params.input_width_px;
  const double scale_y =
      normalised ? image_size.height : double(image_size.height) / params.input_height_px;
  const cv::Rect2d image_box(0, 0, image_size.width, image_size.height);
  std::vector<Detection> candidates;
  for (const cv::Mat& output : outputs) {
    if (output.type() != CV_32F) {
      throw std::invalid_argument("DecodeYoloOutputs: expected CV_32F tensors");
    }
    cv::Mat rows = output;
    if (output.dims == 3 && output.size[0] == 1) {
      rows =
          cv::Mat(output.size[1], output.size[2], CV_32F, const_cast<float*>(output.ptr<float>()));
    } else if (output.dims != 2) {
      throw std::invalid_argument(
          "DecodeYoloOutputs: expected a 2-D tensor or [1, N, 5 + C], got " +
          std::to_string(output.dims) + " dimensions");
    }
    if (rows.cols < 6) {
      throw std::invalid_argument(
          "DecodeYoloOutputs: rows need 5 + at least one class value, got " +
          std::to_string(rows.cols));
    }
    for (int r = 0; r < rows.rows; ++r) {
      const float* row = rows.ptr<float>(r);
      const float* classes = row + 5;
      const int class_count = rows.cols - 5;
      const int best = static_cast<int>(std::max_element(classes, classes + class_count) - classes);
      const double score = normalised ? classes[best] : double(row[4]) * classes[best];
      if (!(score >= params.score_threshold) || !std::isfinite(score)) continue;
      const double cx = row[0] * scale_x;
      const double cy = row[1] * scale_y;
      const double w = row[2] * scale_x;
      const double h = row[3] * scale_y;
      Detection detection;
      detection.box_px = cv::Rect2d(cx - 0.5 * w, cy - 0.5 * h, w, h) & image_box;
      if (detection.box_px.area() <= 0) continue;
      detection.score = std::min(1.0, score);
      detection.class_id = best;
      candidates.push_back(std::move(detection));
    }
  }
  return NonMaxSuppression(std::move(candidates), params.nms_iou_threshold);
}

}  // namespace talon::perception
