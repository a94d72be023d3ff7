#include "tools/talon/detect_verb.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "perception/camera/pinhole_camera.hpp"
#include "perception/detection/colour_and_shape_detector.hpp"
#include "perception/detection/dnn_detector.hpp"
#include "perception/localisation/balloon_localiser.hpp"
#include "perception/pipeline/decode_image.hpp"
#include "perception/pipeline/detect_and_localise.hpp"
#include "tools/mission/detector_choice.hpp"
#include "tools/talon/verb_failed.hpp"

namespace talon::tools {
namespace {

using perception::CameraIntrinsics;
using perception::ColourAndShapeDetectorParams;

// What the user typed, in the units they typed it (degrees at this edge only).
struct DetectOptions {
  std::vector<std::string> images;
  std::string camera;  // WIDTHxHEIGHT@HFOV_DEG, empty: each image's size at 90 degrees
  std::string colour = "red,green,white";
  double diameter_m = 0.45;
  std::string detector = "colour";
  bool json = false;
};

struct CameraSpec {
  bool given = false;  // false: each image's own size at 90 degrees
  int width_px = 0;
  int height_px = 0;
  double hfov_deg = 90.0;
};

CameraSpec ParseCamera(const std::string& text) {
  std::istringstream in(text);
  CameraSpec spec;
  spec.given = true;
  char x = 0;
  char at = 0;
  if (!(in >> spec.width_px >> x >> spec.height_px >> at >> spec.hfov_deg) ||
      (x != 'x' && x != 'X') || at != '@' || !(in >> std::ws).eof()) {
    throw std::invalid_argument("--camera: '" + text +
                                "' is not WIDTHxHEIGHT@HFOV_DEG, e.g. 640x480@90");
  }
  if (spec.width_px <= 0 || spec.height_px <= 0 || !(spec.hfov_deg > 0 && spec.hfov_deg < 180)) {
    throw std::invalid_argument("--camera: '" + text +
                                "' needs a positive size and a field of view in (0, 180) degrees");
  }
  return spec;
}

ColourAndShapeDetectorParams ParseColour(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream in(text);
  for (std::string name; std::getline(in, name, ',');)
    names.push_back(name);
  const bool all_presets = !names.empty() && std::all_of(names.begin(), names.end(), [](auto& n) {
    return n == "red" || n == "green" || n == "white";
  });
  if (all_presets) return ColourAndShapeDetectorParams::ForColours(names);
  if (!std::ifstream(text).good()) {
    throw std::invalid_argument("--colour: '" + text +
                                "' is neither presets (red, green, white, comma-separated) nor "
                                "a readable detector config file");
  }
  return ColourAndShapeDetectorParams::FromFile(text);
}

// The file's bytes; a missing or unreadable file is bad input.
std::vector<std::uint8_t> ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read image '" + path + "' (missing or unreadable)");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

nlohmann::json ToJson(const perception::LocalisedDetection& result, const std::string& colour) {
  const cv::Rect2d& box = result.detection.box_px;
  nlohmann::json balloon = {{"colour", colour},
                            {"class_id", result.detection.class_id},
                            {"score", result.detection.score},
                            {"box_px", {box.x, box.y, box.width, box.height}}};
  if (result.estimate) {
    const auto& e = *result.estimate;
    balloon["range_m"] = e.range_m;
    balloon["range_sigma_m"] = e.range_sigma_m;
    balloon["p_CT_m"] = {e.p_CT.x(), e.p_CT.y(), e.p_CT.z()};
  } else {
    balloon["range_m"] = nullptr;
    balloon["p_CT_m"] = nullptr;
  }
  return balloon;
}

// A colour detection is named by its colour class; a DNN's single class is "balloon".
std::string ClassName(const perception::Detection& detection,
                      const ColourAndShapeDetectorParams& params, bool dnn) {
  if (dnn) return "balloon";
  return params.colours[detection.class_id].name;
}

void PrintText(const std::string& path, const cv::Mat& image,
               const std::vector<perception::LocalisedDetection>& results,
               const ColourAndShapeDetectorParams& params, bool dnn) {
  std::printf("%s  %dx%d  %zu balloon%s\n", path.c_str(), image.cols, image.rows, results.size(),
              results.size() == 1 ? "" : "s");
  for (const auto& result : results) {
    const cv::Rect2d& box = result.detection.box_px;
    std::printf("  %-6s box [%.1f %.1f %.1f %.1f] px  score %.2f",
                ClassName(result.detection, params, dnn).c_str(), box.x, box.y, box.width,
                box.height, result.detection.score);
    if (result.estimate) {
      const auto& e = *result.estimate;
      std::printf("  range %.2f m (+/- %.2f)  p_CT (%.2f, %.2f, %.2f) m\n", e.range_m,
                  e.range_sigma_m, e.p_CT.x(), e.p_CT.y(), e.p_CT.z());
    } else {
      std::printf("  range unknown (could not be localised)\n");
    }
  }
}

void RunDetect(const DetectOptions& options) {
  try {
    const CameraSpec camera_spec =
        options.camera.empty() ? CameraSpec{} : ParseCamera(options.camera);
    const ColourAndShapeDetectorParams params = ParseColour(options.colour);
    const DetectorChoice choice = ParseDetectorChoice(options.detector);
    perception::BalloonLocaliserParams localiser_params;
    localiser_params.diameter_m = options.diameter_m;
    localiser_params.Validate();
    // Read every image first, so a bad one fails before any output.
    std::vector<cv::Mat> images;
    for (const std::string& path : options.images) {
      cv::Mat image = perception::DecodeImage(ReadFileBytes(path), path);
      if (camera_spec.given &&
          (image.cols != camera_spec.width_px || image.rows != camera_spec.height_px)) {
        throw std::invalid_argument("image '" + path + "' is " + std::to_string(image.cols) + "x" +
                                    std::to_string(image.rows) + " but --camera says " +
                                    options.camera);
      }
      images.push_back(std::move(image));
    }
    perception::ColourAndShapeDetector colour_detector(params);
    std::unique_ptr<perception::Detector> dnn_detector;
    if (choice.is_dnn()) {
      dnn_detector = std::make_unique<perception::DnnDetector>(
          perception::DnnDetectorParams::ForTalonModel(choice.dnn_model_path));
    }
    perception::Detector& detector = dnn_detector ? *dnn_detector : colour_detector;
    const auto boxes = choice.is_dnn() ? perception::BoxLocalisation::kBoxSize
                                       : perception::BoxLocalisation::kSegmentColour;
    nlohmann::json report = {{"images", nlohmann::json::array()}};
    for (std::size_t i = 0; i < images.size(); ++i) {
      const double hfov_deg = camera_spec.hfov_deg;
      const perception::PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(
          images[i].cols, images[i].rows, hfov_deg * std::numbers::pi / 180.0));
      const perception::BalloonLocaliser localiser(camera, localiser_params);
      const auto results = perception::DetectAndLocalise(images[i], detector, localiser,
                                                         colour_detector.segmenter(), {}, boxes);
      if (!options.json) {
        PrintText(options.images[i], images[i], results, params, choice.is_dnn());
        continue;
      }
      nlohmann::json entry = {{"path", options.images[i]},
                              {"width_px", images[i].cols},
                              {"height_px", images[i].rows},
                              {"hfov_deg", hfov_deg},
                              {"balloons", nlohmann::json::array()}};
      for (const auto& result : results) {
        entry["balloons"].push_back(
            ToJson(result, ClassName(result.detection, params, choice.is_dnn())));
      }
      report["images"].push_back(std::move(entry));
    }
    if (options.json) std::printf("%s\n", report.dump(2).c_str());
  } catch (const std::invalid_argument& e) {
    // Bad input, as a bad option is: one line and exit 2.
    std::fprintf(stderr, "talon detect: %s\n", e.what());
    throw VerbFailed(2);
  }
}

}  // namespace

void AddDetectVerb(CLI::App& app) {
  auto options = std::make_shared<DetectOptions>();
  CLI::App* detect = app.add_subcommand(
      "detect", "Detect and localise balloons in image files: box, range, camera-frame position");
  detect->add_option("images", options->images, "Image files (PNG, JPEG, ...)")->required();
  detect->add_option("--camera", options->camera,
                     "Camera WIDTHxHEIGHT@HFOV_DEG (default: the image's size at 90 degrees)");
  detect
      ->add_option("--colour", options->colour,
                   "Balloon colours: red, green, white, comma-separated, or a detector "
                   "config file (YAML or JSON)")
      ->capture_default_str();
  detect->add_option("--diameter", options->diameter_m, "Balloon diameter, m")
      ->capture_default_str();
  detect
      ->add_option("--detector", options->detector,
                   "colour, or dnn:MODEL.onnx (tools/training/; boxes ranged from their size)")
      ->capture_default_str();
  detect->add_flag("--json", options->json, "Print JSON instead of text");
  detect->callback([options] { RunDetect(*options); });
}

}  // namespace talon::tools
