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

BlobRef BlobFromJson(const json& value, const char* key, const std::string& where) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number_integer() ||
      !value[1].is_number_integer() || value[0].get<std::int64_t>() < 0 ||
      value[1].get<std::int64_t>() <= 0) {
    Bad(where, std::string("whose \"") + key + "\" is not [offset, bytes]");
  }
  return {value[0].get<std::int64_t>(), value[1].get<std::int64_t>()};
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
    out.track_id = item.value("id", std::int64_t{-1});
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
  record.uav = json.value("uav", 0);
  const auto& size = Field(json, "size_px", where);
  if (!size.is_array() || size.size() != 2 || !size[0].is_number_integer() ||
      !size[1].is_number_integer() || size[0].get<int>() <= 0 || size[1].get<int>() <= 0) {
    Bad(where, "whose \"size_px\" is not [width, height]");
  }
  record.width_px = size[0].get<int>();
  record.height_px = size[1].get<int>();
  record.image = BlobFromJson(Field(json, "image", where), "image", where);
  if (json.contains("depth")) record.depth = BlobFromJson(json["depth"], "depth", where);
  record.depth_max_m = json.value("depth_max_m", 10.0);
  record.detections = BoxesFromJson(json, "detections", where);
  record.tracks = BoxesFromJson(json, "tracks", where);
  if (const auto target = json.find("target"); target != json.end() && target->is_object()) {
    if (target->contains("id") && (*target)["id"].is_number_integer()) {
      record.target_id = (*target)["id"].get<int>();
    }
    record.target_track_id = target->value("track", std::int64_t{-1});
  }
  record.approaching = json.value("approaching", false);
  return record;
}

}  // namespace

}  // namespace talon::frames
