#include "tools/dataset/dataset_evaluation.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

namespace talon::tools {
namespace {

namespace fs = std::filesystem;

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("'" + path.string() + "' is missing: not a talon dataset");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument("'" + path.string() + "' is not JSON: " + error.what());
  }
}

// COCO boxes are from the image's edge; Detection's are pixel-edge coordinates (x - 0.5).
cv::Rect2d FromCoco(const nlohmann::json& bbox) {
  return {bbox[0].get<double>() - 0.5, bbox[1].get<double>() - 0.5, bbox[2].get<double>(),
          bbox[3].get<double>()};
}

}  // namespace

DatasetEvaluation EvaluateOnDataset(perception::Detector& detector, const std::string& dir,
                                    double iou_threshold, double score_threshold) {
  const nlohmann::json coco = ReadJson(fs::path(dir) / "annotations.json");
  std::map<int, std::size_t> slot;
  std::vector<perception::LabelledImage> images;
  std::vector<std::vector<std::string>> colours;
  for (const auto& image : coco.at("images")) {
    slot[image.at("id").get<int>()] = images.size();
    images.emplace_back();
    colours.emplace_back();
  }
  DatasetEvaluation result;
  for (const auto& a : coco.at("annotations")) {
    const std::size_t k = slot.at(a.at("image_id").get<int>());
    perception::LabelledBox box;
    box.id = a.at("id").get<std::int64_t>();
    box.box_px = FromCoco(a.at("bbox"));
    images[k].truth.push_back(box);
    colours[k].push_back(a.value("colour", "unknown"));
    ++result.truth_boxes;
  }
  double seconds = 0;
  std::size_t k = 0;
  for (const auto& entry : coco.at("images")) {
    const fs::path path = fs::path(dir) / entry.at("file_name").get<std::string>();
    const cv::Mat image = cv::imread(path.string(), cv::IMREAD_COLOR);
    if (image.empty()) throw std::invalid_argument("cannot read image '" + path.string() + "'");
    const auto start = std::chrono::steady_clock::now();
    images[k].detections = detector.Detect(image);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (perception::Detection& d : images[k].detections)
      d.class_id = 0;  // class-agnostic: a balloon is a balloon
    ++k;
  }
  result.images = static_cast<int>(images.size());
  result.detect_ms_per_frame = images.empty() ? 0 : 1e3 * seconds / images.size();
  result.metrics = perception::EvaluateDetections(images, iou_threshold, score_threshold);
  // Per colour: the same detections against that colour's balloons only; recall is what
  // counts there (the other colours' true detections would read as false positives).
  std::map<std::string, bool> seen;
  for (const auto& list : colours)
    for (const std::string& c : list)
      seen[c] = true;
  for (const auto& [colour, unused] : seen) {
    std::vector<perception::LabelledImage> subset = images;
    int truth = 0;
    for (std::size_t i = 0; i < subset.size(); ++i) {
      subset[i].truth.clear();
      for (std::size_t j = 0; j < images[i].truth.size(); ++j) {
        if (colours[i][j] == colour) subset[i].truth.push_back(images[i].truth[j]);
      }
      truth += static_cast<int>(subset[i].truth.size());
    }
    result.truth_by_colour[colour] = truth;
    result.recall_by_colour[colour] =
        perception::EvaluateDetections(subset, iou_threshold, score_threshold).recall;
  }
  return result;
}

}  // namespace talon::tools
