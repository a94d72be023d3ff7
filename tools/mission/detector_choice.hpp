#pragma once

#include <optional>
#include <string>

#include "perception/pipeline/balloon_pipeline.hpp"

namespace talon::tools {

/// What `--detector` says (talon run, test, detect): "colour" (the colour-and-shape detector,
/// the default) or "dnn:MODEL.onnx" (a model from tools/training/, run by DnnDetector; its
/// detections are boxes of class 0, ranged from their size, fused with depth where there is a
/// depth image).
struct DetectorChoice {
  std::string dnn_model_path;  ///< empty: colour

  bool is_dnn() const { return !dnn_model_path.empty(); }
  /// Sets the pipeline's detector and how its box-only detections are localised.
  void ApplyTo(perception::BalloonPipelineParams& params) const;
};

/// The model path of a "dnn:MODEL.onnx" --detector text; nullopt for any other text. Unchecked:
/// ParseDetectorChoice checks it.
std::optional<std::string> DnnModelPathOf(const std::string& text);

/// Parses and checks --detector before take-off: an unknown kind, or a model that is missing
/// or that OpenCV cannot load, throws std::invalid_argument saying which and what was expected.
DetectorChoice ParseDetectorChoice(const std::string& text);

}  // namespace talon::tools
