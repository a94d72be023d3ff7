#include "tools/viewer/frame_page_data.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "tools/frames/frame_sidecar.hpp"
#include "tools/frames/frames_error.hpp"

namespace talon::viewer {
namespace {

std::string DataUri(const std::vector<unsigned char>& bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out = "data:image/jpeg;base64,";
  out.reserve(out.size() + (bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = bytes[i] << 16 | bytes[i + 1] << 8 | bytes[i + 2];
    out += {kDigits[v >> 18], kDigits[(v >> 12) & 63], kDigits[(v >> 6) & 63], kDigits[v & 63]};
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned v = bytes[i] << 16 | (two ? bytes[i + 1] << 8 : 0);
    out += {kDigits[v >> 18], kDigits[(v >> 12) & 63], two ? kDigits[(v >> 6) & 63] : '=', '='};
  }
  return out;
}

std::string FrameName(const frames::FrameRecord& record, const char* what) {
  char text[80];
  std::snprintf(text, sizeof text, "%s of UAV %d at t=%.3f s", what, record.uav, record.t_s);
  return text;
}

void WriteJpeg(const FramesDir& files, std::size_t k, const std::vector<unsigned char>& bytes) {
  const std::string path =
      (std::filesystem::path(files.dir) / (std::to_string(k) + ".jpg")).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace

PageFrames FramesForPage(const FrameIndex& index, const FramesDir* files) {
  PageFrames out;
  nlohmann::json& page = out.meta;
  page = {{"file", index.sidecar_name},
          {"error", nullptr},
          {"problems", index.problems},
          {"notes", index.notes},
          {"frames", nlohmann::json::array()}};
  if (files != nullptr) page["images_dir"] = files->url;
  if (index.sidecar_name.empty()) return out;
  std::optional<frames::FrameSidecarReader> sidecar;
  try {
    sidecar.emplace(index.sidecar_path);
  } catch (const frames::FramesError& error) {
    page["error"] = error.what();
    return out;
  }
  std::size_t next_file = 0;
  for (const frames::FrameRecord& record : index.records) {
    nlohmann::json frame = frames::ToJson(record);
    frame.erase("type");
    const std::size_t first = out.images.size();
    try {
      const std::vector<unsigned char> image =
          sidecar->Read(record.image, FrameName(record, "frame"));
      std::optional<std::vector<unsigned char>> depth;
      if (record.depth) depth = sidecar->Read(*record.depth, FrameName(record, "depth image"));
      if (files == nullptr) {
        out.images.push_back(DataUri(image));
        if (depth) out.images.push_back(DataUri(*depth));
      } else {
        WriteJpeg(*files, next_file, image);
        if (depth) WriteJpeg(*files, next_file + 1, *depth);
      }
      const std::size_t k = files == nullptr ? first : next_file;
      frame["image"] = k;
      if (depth) frame["depth"] = k + 1;
      next_file += depth ? 2 : 1;
    } catch (const frames::FramesError& error) {
      out.images.resize(first);
      frame.erase("image");
      frame.erase("depth");
      frame["error"] = error.what();
    }
    page["frames"].push_back(std::move(frame));
  }
  return out;
}

}  // namespace talon::viewer
