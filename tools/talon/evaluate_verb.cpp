#include "tools/talon/evaluate_verb.hpp"

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "perception/detection/colour_and_shape_detector.hpp"
#include "perception/detection/dnn_detector.hpp"
#include "tools/dataset/dataset_evaluation.hpp"
#include "tools/mission/detector_choice.hpp"
#include "tools/talon/verb_failed.hpp"

namespace talon::tools {
namespace {

struct EvaluateOptions {
  std::string data;
  std::string detector = "colour";
  double iou = 0.5;
  std::optional<double> score;
  bool json = false;
};

void RunEvaluate(const EvaluateOptions& options) {
  DatasetEvaluation result;
  double score = 0;
  try {
    const DetectorChoice choice = ParseDetectorChoice(options.detector);
    std::unique_ptr<perception::Detector> detector;
    if (choice.is_dnn()) {
      auto params = perception::DnnDetectorParams::ForTalonModel(choice.dnn_model_path);
      // Every box down to 0.01, so the precision-recall curve (AP) reaches full recall;
      // precision and recall are read at the mission's threshold unless --score says.
      score = options.score.value_or(params.decode.score_threshold);
      params.decode.score_threshold = 0.01;
      detector = std::make_unique<perception::DnnDetector>(params);
    } else {
      score = options.score.value_or(0.0);
      detector = std::make_unique<perception::ColourAndShapeDetector>(
          perception::ColourAndShapeDetectorParams::ForColours({"red", "green", "white"}));
    }
    result = EvaluateOnDataset(*detector, options.data, options.iou, score);
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "talon evaluate: %s\n", error.what());
    throw VerbFailed(2);
  }
  const auto& m = result.metrics;
  nlohmann::json report = {{"data", options.data},
                           {"detector", options.detector},
                           {"images", result.images},
                           {"truth_boxes", result.truth_boxes},
                           {"iou_threshold", options.iou},
                           {"score_threshold", score},
                           {"true_positives", m.true_positives},
                           {"false_positives", m.false_positives},
                           {"false_negatives", m.false_negatives},
                           {"precision", m.precision},
                           {"recall", m.recall},
                           {"map", m.mean_average_precision},
                           {"recall_by_colour", result.recall_by_colour},
                           {"truth_by_colour", result.truth_by_colour},
                           {"detect_ms_per_frame", result.detect_ms_per_frame}};
  if (options.json) {
    std::printf("%s\n", report.dump(2).c_str());
    return;
  }
  std::printf("%s on %s: %d images, %d balloons\n", options.detector.c_str(), options.data.c_str(),
              result.images, result.truth_boxes);
  std::printf("  precision %.3f  recall %.3f  (score >= %.2f, IoU %.2f)  mAP@%.2f %.3f\n",
              m.precision, m.recall, score, options.iou, options.iou, m.mean_average_precision);
  for (const auto& [colour, recall] : result.recall_by_colour) {
    std::printf("  %-7s recall %.3f of %d\n", colour.c_str(), recall,
                result.truth_by_colour[colour]);
  }
  std::printf("  %.2f ms/frame\n", result.detect_ms_per_frame);
}

}  // namespace

void AddEvaluateVerb(CLI::App& app) {
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* verb = app.add_subcommand(
      "evaluate", "Score a detector on a talon dataset folder: precision, recall, mAP");
  verb->add_option("--data", options->data, "a talon dataset folder")->required();
  verb->add_option("--detector", options->detector, "colour, or dnn:MODEL.onnx")
      ->capture_default_str();
  verb->add_option("--iou", options->iou, "IoU a detection needs to match a label")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  verb->add_option("--score", options->score,
                   "score threshold for precision and recall (default: dnn 0.4, colour 0)")
      ->check(CLI::Range(0.0, 1.0));
  verb->add_flag("--json", options->json, "print JSON");
  verb->callback([options] { RunEvaluate(*options); });
}

}  // namespace talon::tools
