#include "tools/dataset/dataset_writer.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <ostream>
#include <stdexcept>

#include "tools/dataset/dataset_sample.hpp"

namespace talon::tools {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFormat = "talon-dataset";
constexpr int kVersion = 1;

std::string Stem(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%06d", index);
  return name;
}

void WriteText(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write '" + tmp.string() + "'");
  }
  fs::rename(tmp, path);
}

std::string YoloLabels(const DatasetSample& sample, int width_px, int height_px) {
  std::string text;
  char line[128];
  for (const DatasetLabel& label : sample.labels) {
    const cv::Rect2d& b = label.box_px;
    std::snprintf(line, sizeof line, "0 %.6f %.6f %.6f %.6f\n",
                  (b.x + 0.5 + 0.5 * b.width) / width_px, (b.y + 0.5 + 0.5 * b.height) / height_px,
                  b.width / width_px, b.height / height_px);
    text += line;
  }
  return text;
}

// The manifest's parameters must match the ones asked for: resuming into a set drawn from
// another seed would mix two data sets under one manifest.
void CheckOrWriteManifest(const DatasetParams& params, const fs::path& dir,
                          const std::string& command_line) {
  const fs::path path = dir / "manifest.json";
  nlohmann::json manifest = {{"format", kFormat},
                             {"version", kVersion},
                             {"params", params.ToJson()},
                             {"command", command_line},
                             {"classes", {"balloon"}},
                             {"layout",
                              {{"images", "images/NNNNNN.png"},
                               {"labels", "labels/NNNNNN.txt (YOLO: class cx cy w h, normalised)"},
                               {"coco", "annotations.json"}}}};
  if (fs::exists(path)) {
    nlohmann::json existing;
    try {
      existing = nlohmann::json::parse(std::ifstream(path));
    } catch (const nlohmann::json::exception& error) {
      throw std::invalid_argument("'" + path.string() + "' is not JSON: " + error.what());
    }
    if (existing.value("format", "") != kFormat ||
        existing.value("params", nlohmann::json()) != manifest["params"]) {
      throw std::invalid_argument("'" + dir.string() +
                                  "' holds a data set made with other parameters (see its "
                                  "manifest.json); choose another --out or the same options");
    }
    return;
  }
  WriteText(path, manifest.dump(2) + "\n");
}

nlohmann::json CocoImage(const DatasetParams& params, int index) {
  return {{"id", index},
          {"file_name", "images/" + Stem(index) + ".png"},
          {"width", params.width_px},
          {"height", params.height_px}};
}

}  // namespace

DatasetWriteStats WriteDataset(const DatasetParams& params, const std::string& out_dir,
                               const std::string& command_line, std::ostream& progress) {
  params.Validate();
  const fs::path dir(out_dir);
  std::error_code error;
  fs::create_directories(dir / "images", error);
  fs::create_directories(dir / "labels", error);
  if (!fs::is_directory(dir / "images") || !fs::is_directory(dir / "labels")) {
    throw std::runtime_error("cannot make the folders of '" + out_dir + "'");
  }
  CheckOrWriteManifest(params, dir, command_line);
  nlohmann::json coco = {
      {"info", {{"description", "Talon simulated balloons"}, {"seed", params.seed}}},
      {"categories", {{{"id", 0}, {"name", "balloon"}}}},
      {"images", nlohmann::json::array()},
      {"annotations", nlohmann::json::array()}};
  DatasetWriteStats stats;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < params.count; ++i) {
    const fs::path image_path = dir / "images" / (Stem(i) + ".png");
    const fs::path label_path = dir / "labels" / (Stem(i) + ".txt");
    const DatasetSample sample = DrawDatasetSample(params, i);
    const bool done = fs::exists(label_path) && fs::exists(image_path);
    if (done) {
      ++stats.skipped;
    } else {
      const cv::Mat image = RenderDatasetSample(sample);
      if (!cv::imwrite(image_path.string(), image)) {
        throw std::runtime_error("cannot write '" + image_path.string() + "'");
      }
      WriteText(label_path, YoloLabels(sample, params.width_px, params.height_px));
      ++stats.rendered;
    }
    stats.negatives += sample.labels.empty() ? 1 : 0;
    coco["images"].push_back(CocoImage(params, i));
    for (const DatasetLabel& label : sample.labels) {
      const cv::Rect2d& b = label.box_px;
      coco["annotations"].push_back({{"id", stats.boxes},
                                     {"image_id", i},
                                     {"category_id", 0},
                                     {"bbox", {b.x + 0.5, b.y + 0.5, b.width, b.height}},
                                     {"area", b.area()},
                                     {"iscrowd", 0},
                                     {"colour", label.colour_name},
                                     {"range_m", label.range_m},
                                     {"diameter_m", label.diameter_m}});
      ++stats.boxes;
    }
    stats.render_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!done || i + 1 == params.count) {
      const double rate = stats.render_s > 0 ? stats.rendered / stats.render_s : 0.0;
      progress << "[" << (i + 1) << "/" << params.count << "] " << Stem(i) << ".png "
               << (done ? "kept" : "rendered") << " (" << sample.labels.size() << " balloon"
               << (sample.labels.size() == 1 ? "" : "s") << "), " << rate << " images/s\n";
    }
  }
  WriteText(dir / "annotations.json", coco.dump() + "\n");
  return stats;
}

}  // namespace talon::tools
