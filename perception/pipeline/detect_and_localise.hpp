#pragma once

#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "perception/detection/colour_segmenter.hpp"
#include "perception/detection/detector.hpp"
#include "perception/localisation/balloon_estimate.hpp"
#include "perception/localisation/balloon_localiser.hpp"
#include "perception/pipeline/balloon_pipeline.hpp"

namespace talon::perception {

/// A detection and, when its outline could be fitted, where the balloon is.
struct LocalisedDetection {
  Detection detection;
  std::optional<BalloonEstimate> estimate;
};

/// One image, no tracking: detect, localise each detection from its outline (or, for a
/// box-only detector, by segmenting its box for its class with `segmenter`, or with
/// BoxLocalisation::kBoxSize from the box's size), and order
/// nearest first by depth; detections that could not be localised come last, in detector
/// order. For offline checks and the `talon detect` verb; the mission uses BalloonPipeline.
std::vector<LocalisedDetection> DetectAndLocalise(
    const cv::Mat& image_bgr, Detector& detector, const BalloonLocaliser& localiser,
    const ColourSegmenter& segmenter, const DetectorContext& context = {},
    BoxLocalisation boxes = BoxLocalisation::kSegmentColour);

}  // namespace talon::perception
