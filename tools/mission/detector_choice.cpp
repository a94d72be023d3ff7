#include "tools/mission/detector_choice.hpp"

#include <filesystem>
#include <stdexcept>

#include "perception/detection/dnn_detector.hpp"

namespace talon::tools {

void DetectorChoice::ApplyTo(perception::BalloonPipelineParams& params) const {
  params.dnn_model_path = dnn_model_path;
  params.box_localisation = is_dnn() ? perception::BoxLocalisation::kBoxSize
                                     : perception::BoxLocalisation::kSegmentColour;
}

std::optional<std::string> DnnModelPathOf(const std::string& text) {
  constexpr std::string_view kPrefix = "dnn:";
  if (!text.starts_with(kPrefix)) return std::nullopt;
  return text.substr(kPrefix.size());
}

DetectorChoice ParseDetectorChoice(const std::string& text) {
  if (text == "colour") return {};
  const std::optional<std::string> model_path = DnnModelPathOf(text);
  if (!model_path) {
    throw std::invalid_argument("--detector: '" + text +
                                "' is neither 'colour' nor 'dnn:MODEL.onnx'");
  }
  DetectorChoice choice{*model_path};
  if (choice.dnn_model_path.empty() || !std::filesystem::is_regular_file(choice.dnn_model_path)) {
    throw std::invalid_argument("--detector: cannot read model '" + choice.dnn_model_path +
                                "' (missing or not a file)");
  }
  // Loaded once here so a file OpenCV cannot read fails before take-off, not in flight.
  try {
    perception::DnnDetector probe(
        perception::DnnDetectorParams::ForTalonModel(choice.dnn_model_path));
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string("--detector: ") + error.what());
  }
  return choice;
}

}  // namespace talon::tools
