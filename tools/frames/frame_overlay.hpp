#pragma once

#include <opencv2/core/mat.hpp>

#include "tools/frames/frame_record.hpp"

namespace talon::frames {

/// Draws on a frame what the mission made of it, as the viewer page does: each detection a
/// thin box in its colour with its score, each track a thicker box with its id (solid once
/// confirmed, grey while tentative), the target's track in magenta, labelled "target N".
/// Boxes are in pixel-edge coordinates (perception::Detection): a box [99.5, 139.5] outlines
/// the pixels 100..139. `image_bgr` must be the frame's own size (CV_8UC3).
void DrawFrameOverlay(const FrameRecord& record, cv::Mat& image_bgr);

/// The overlay's colour for a detection of colour class `name` (BGR).
cv::Scalar OverlayColour(const std::string& name);

/// The depth image false-coloured (near red, far blue, TURBO) over 0..max_m; black where the
/// camera measured nothing (0).
cv::Mat FalseColourDepth(const cv::Mat& depth_m, double max_m);

}  // namespace talon::frames
