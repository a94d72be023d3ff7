#pragma once

#include <opencv2/core/mat.hpp>
#include <vector>

#include "perception/detection/detection.hpp"

namespace talon::perception {

/// How a YOLO network lays out its output rows [cx, cy, w, h, objectness, class scores...].
enum class YoloOutputLayout {
  /// OpenCV's Darknet "yolo"/"region" layer: box normalised to [0, 1] of the network input,
  /// class columns already multiplied by objectness.
  kDarknetNormalised,
  /// Exported ONNX heads (YOLOv5 style): box in network-input pixels, class columns are
  /// conditional probabilities to be multiplied by objectness.
  kInputPixelsObjectness,
};

/// Parameters of DecodeYoloOutputs.
struct YoloDecodeParams {
  YoloOutputLayout layout = YoloOutputLayout::kDarknetNormalised;
  int input_width_px = 416;  ///< the network input the image was stretched to
  int input_height_px = 416;
  double score_threshold = 0.5;  ///< objectness x class probability
  double nms_iou_threshold = 0.45;

  /// Throws std::invalid_argument naming the first bad field.
  void Validate() const;
};

/// Decodes YOLO output tensors (each CV_32F, rows of 5 + classes values; 3-D tensors
/// [1, N, 5 + C] are accepted too) into detections in image pixels for an image of
/// image_size that was stretched (not letterboxed) to the network input; keeps each row's
/// best class when its score reaches score_threshold, then applies per-class
/// NonMaxSuppression with nms_iou_threshold. Boxes are clipped to the image. Throws
/// std::invalid_argument on a tensor of another shape or type.
std::vector<Detection> DecodeYoloOutputs(const std::vector<cv::Mat>& outputs,
                                         const YoloDecodeParams& params,
                                         const cv::Size& image_size);

}  // namespace talon::perception
