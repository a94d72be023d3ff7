#include "tools/frames/frame_record.hpp"

#include <algorithm>
#include <cmath>

#include "tools/frames/frames_error.hpp"

namespace talon::frames {
namespace {

using nlohmann::json;

// A tenth of a pixel and a thousandth of a score are finer than any overlay shows.
double Round(double value, double per_unit) {
  return std::round(value * per_unit) / per_unit;
}

json BoxJson(const cv::Rect2d& box) {
  return {Round(box.x, 10.0), Round(box.y, 10.0), Round(box.width, 10.0), Round(box.height, 10.0)};
}

json FrameBoxJson(const FrameBox& box, bool track) {
  json out = {
      {"box", BoxJson(box.box_px)}, {"colour", box.colour}, {"score", Round(box.score, 1000.0)}};
  if (track) {
    out["id"] = box.track_id;
    out["confirmed"] = box.confirmed;
  }
  return out;
}

[[noreturn]] void Bad(const std::string& where, const std::string& what) {
  throw FramesError(where + ": a frame record " + what);
}

const json& Field(const json& object, const char* key, const std::string& where) {
  const auto found = object.find(key);
  if (found == object.end()) Bad(where, std::string("without \"") + key + "\"");
  return *found;
}

double Number(const json& object, const char* key, const std::string& where) {
  const json& value = Field(object, key, where);
  if (!value.is_number() || !std::isfinite(value.get<double>())) {
    Bad(where, std::string("whose \"") + key + "\" is not a finite number");
  }
  return value.get<double>();
}

// A whole number within [low, high], or `fallback` when absent. Read as a double first, so a
// float like 1e114 is refused before any cast (which would be undefined behaviour).
std::int64_t Whole(const json& object, const char* key, std::int64_t fallback, std::int64_t low,
                   std::int64_t high, const std::string& where) {
  const auto found = object.find(key);
  if (found == object.end()) return fallback;
  const double value = found->is_number() ? found->get<double>() : std::nan("");
  if (!std::isfinite(value) || std::floor(value) != value || value < static_cast<double>(low) ||
      value > static_cast<double>(high)) {
    Bad(where, std::string("whose \"") + key + "\" is not a whole number in [" +
                   std::to_string(low) + ", " + std::to_string(high) + "]");
  }
  return static_cast<std::int64_t>(value);
}

constexpr std::int64_t kMaxId = std::int64_t{1} << 53;
constexpr std::int64_t kMaxBytes = std::int64_t{1} << 40;

BlobRef BlobFromJson(const json& value, const char* key, const std::string& where) {
  if (!value.is_array() || value.size() != 2) {
    Bad(where, std::string("whose \"") + key + "\" is not [offset, bytes]");
  }
  const json pair = {{"offset", value[0]}, {"bytes", value[1]}};
  return {Whole(pair, "offset", -1, 0, kMaxBytes, where),
          Whole(pair, "bytes", -1, 1, kMaxBytes, where)};
}

std::vector<FrameBox> BoxesFromJson(const json& record, const char* key, const std::string& where) {
  std::vector<FrameBox> boxes;
  const auto found = record.find(key);
  if (found == record.end()) return boxes;
  if (!found->is_array()) Bad(where, std::string("whose \"") + key + "\" is not a list");
  for (const json& item : *found) {
    if (!item.is_object()) Bad(where, std::string("whose \"") + key + "\" holds a non-object");
    const json& box = Field(item, "box", where);
    if (!box.is_array() || box.size() != 4 ||
        !std::all_of(box.begin(), box.end(), [](const json& v) { return v.is_number(); })) {
      Bad(where, "with a box that is not [x, y, width, height]");
    }
    FrameBox out;
    out.box_px = cv::Rect2d(box[0].get<double>(), box[1].get<double>(), box[2].get<double>(),
                            box[3].get<double>());
    out.colour = item.value("colour", "");
    out.score = item.value("score", 0.0);
    out.track_id = Whole(item, "id", -1, -1, kMaxId, where);
    out.confirmed = item.value("confirmed", false);
    boxes.push_back(std::move(out));
  }
  return boxes;
}

FrameRecord RecordFromJson(const json& json, const std::string& where);

}  // namespace

const FrameBox* FrameRecord::TargetTrack() const {
  if (!target_id || target_track_id < 0) return nullptr;
  for (const FrameBox& track : tracks) {
    if (track.track_id == target_track_id) return &track;
  }
  return nullptr;
}

json ToJson(const FrameRecord& record) {
  json out = {{"type", "frame"},
              {"t", Round(record.t_s, 1000.0)},
              {"uav", record.uav},
              {"size_px", {record.width_px, record.height_px}},
              {"image", {record.image.offset, record.image.bytes}}};
  if (record.depth) {
    out["depth"] = {record.depth->offset, record.depth->bytes};
    out["depth_max_m"] = record.depth_max_m;
  }
  out["detections"] = json::array();
  for (const FrameBox& box : record.detections)
    out["detections"].push_back(FrameBoxJson(box, false));
  out["tracks"] = json::array();
  for (const FrameBox& box : record.tracks)
    out["tracks"].push_back(FrameBoxJson(box, true));
  if (record.target_id) {
    out["target"] = {{"id", *record.target_id}, {"track", record.target_track_id}};
  }
  if (record.approaching) out["approaching"] = true;
  return out;
}

FrameRecord FrameRecordFromJson(const json& json, const std::string& where) {
  try {
    return RecordFromJson(json, where);
  } catch (const nlohmann::json::exception& error) {
    Bad(where, std::string("with a field of the wrong type (") + error.what() + ")");
  }
}

namespace {

FrameRecord RecordFromJson(const json& json, const std::string& where) {
  if (!json.is_object()) Bad(where, "that is not an object");
  FrameRecord record;
  record.t_s = Number(json, "t", where);
  record.uav = static_cast<int>(Whole(json, "uav", 0, 0, 1 << 20, where));
  const auto& size = Field(json, "size_px", where);
  if (!size.is_array() || size.size() != 2) Bad(where, "whose \"size_px\" is not [width, height]");
  const nlohmann::json sizes = {{"width", size[0]}, {"height", size[1]}};
  record.width_px = static_cast<int>(Whole(sizes, "width", 0, 1, 1 << 16, where));
  record.height_px = static_cast<int>(Whole(sizes, "height", 0, 1, 1 << 16, where));
  record.image = BlobFromJson(Field(json, "image", where), "image", where);
  if (json.contains("depth")) record.depth = BlobFromJson(json["depth"], "depth", where);
  record.depth_max_m = json.value("depth_max_m", 10.0);
  record.detections = BoxesFromJson(json, "detections", where);
  record.tracks = BoxesFromJson(json, "tracks", where);
  if (const auto target = json.find("target"); target != json.end() && target->is_object()) {
    if (target->contains("id")) {
      record.target_id = static_cast<int>(Whole(*target, "id", 0, -(1 << 30), 1 << 30, where));
    }
    record.target_track_id = Whole(*target, "track", -1, -1, kMaxId, where);
  }
  record.approaching = json.value("approaching", false);
  return record;
}

}  // namespace

}  // namespace talon::frames
