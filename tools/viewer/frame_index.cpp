#include "tools/viewer/frame_index.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "tools/frames/frames_error.hpp"
#include "tools/viewer/trace_record.hpp"

namespace talon::viewer {
namespace {

std::string Box(const cv::Rect2d& box) {
  char text[80];
  std::snprintf(text, sizeof text, "[%.1f %.1f %.1f %.1f]", box.x, box.y, box.width, box.height);
  return text;
}

}  // namespace

const frames::FrameRecord* FrameIndex::Nearest(int uav, double t_s) const {
  const frames::FrameRecord* best = nullptr;
  const auto first =
      std::lower_bound(records.begin(), records.end(), std::make_pair(uav, t_s),
                       [](const frames::FrameRecord& r, const std::pair<int, double>& key) {
                         return std::make_pair(r.uav, r.t_s) < key;
                       });
  // The nearest is the first at or after t_s, or the one before it.
  for (auto it : {first, first == records.begin() ? records.end() : std::prev(first)}) {
    if (it == records.end() || it->uav != uav) continue;
    if (best == nullptr || std::abs(it->t_s - t_s) < std::abs(best->t_s - t_s)) best = &*it;
  }
  return best;
}

FrameIndex ReadFrameIndex(const std::vector<std::string>& lines, const std::string& trace_path) {
  FrameIndex index;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    // The header naming the sidecar, frame records and frames_capped events all say "frame;
    // most lines are ticks, not worth parsing twice.
    if (lines[i].find("\"frame") == std::string::npos) continue;
    const nlohmann::json record = ParseRecord(lines[i]);
    if (!record.is_object()) continue;
    const std::string type = StringField(record, "type");
    const std::string where = trace_path + ":" + std::to_string(i + 1);
    if (type == "header" && index.sidecar_name.empty()) {
      const auto run = record.find("run");
      if (run != record.end() && run->is_object() && run->contains("frames")) {
        index.sidecar_name = StringField((*run)["frames"], "file");
      }
    } else if (type == "frame") {
      try {
        index.records.push_back(frames::FrameRecordFromJson(record, where));
      } catch (const frames::FramesError& error) {
        index.problems.push_back(error.what());
      }
    } else if (type == "event" && StringField(record, "kind") == "frames_capped") {
      index.notes.push_back(StringField(record, "text"));
    }
  }
  if (!index.sidecar_name.empty()) {
    // By its name alone, so a header cannot point the viewer at another folder.
    const std::filesystem::path name = std::filesystem::path(index.sidecar_name).filename();
    index.sidecar_path = (std::filesystem::path(trace_path).parent_path() / name).string();
  }
  std::stable_sort(index.records.begin(), index.records.end(),
                   [](const frames::FrameRecord& a, const frames::FrameRecord& b) {
                     return std::make_pair(a.uav, a.t_s) < std::make_pair(b.uav, b.t_s);
                   });
  return index;
}

std::string DescribeFrame(const frames::FrameRecord& record) {
  char head[160];
  std::snprintf(head, sizeof head,
                "frame t=%.3f s (UAV %d, %dx%d px%s), %zu detection(s), %zu track(s)", record.t_s,
                record.uav, record.width_px, record.height_px, record.depth ? ", with depth" : "",
                record.detections.size(), record.tracks.size());
  std::string text = head;
  if (record.target_id) {
    text += ", target " + std::to_string(*record.target_id);
    const frames::FrameBox* target = record.TargetTrack();
    text +=
        target ? " (track " + std::to_string(target->track_id) + ", in view)" : " (not in view)";
  }
  text += '\n';
  for (const frames::FrameBox& box : record.detections) {
    char line[160];
    std::snprintf(line, sizeof line, "  detection %s %.2f %s\n", box.colour.c_str(), box.score,
                  Box(box.box_px).c_str());
    text += line;
  }
  for (const frames::FrameBox& box : record.tracks) {
    char line[200];
    std::snprintf(line, sizeof line, "  track #%lld %s %.2f %s %s%s\n",
                  static_cast<long long>(box.track_id), box.colour.c_str(), box.score,
                  Box(box.box_px).c_str(), box.confirmed ? "confirmed" : "tentative",
                  &box == record.TargetTrack() ? "  <- target" : "");
    text += line;
  }
  return text;
}

}  // namespace talon::viewer
