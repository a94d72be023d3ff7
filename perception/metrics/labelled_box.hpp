#pragma once

#include <cstdint>
#include <opencv2/core/types.hpp>

namespace talon::perception {

/// A box with an identity: a ground-truth object or a tracker's hypothesis in one frame.
struct LabelledBox {
  std::int64_t id = 0;  ///< track or object id, stable across frames
  cv::Rect2d box_px;
  int class_id = 0;
};

}  // namespace talon::perception
