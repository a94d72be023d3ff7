#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <opencv2/core/types.hpp>
#include <optional>
#include <string>
#include <vector>

namespace talon::frames {

/// Where one JPEG lies in the sidecar: its first byte's offset and its length.
struct BlobRef {
  std::int64_t offset = 0;
  std::int64_t bytes = 0;
};

/// A box perception drew on a frame: a detection (track_id -1) or a track.
struct FrameBox {
  cv::Rect2d box_px;  ///< pixel-edge coordinates of the full camera image
  std::string colour;
  double score = 0.0;
  std::int64_t track_id = -1;
  bool confirmed = false;
};

/// One kept frame (`"type":"frame"` in the trace, tools/frames/README.md): the forward camera's
/// image as it crossed the Platform, when it was exposed, and what the mission made of it:
/// the detector's boxes, the tracker's tracks, the target the leaves were working on.
struct FrameRecord {
  double t_s = 0.0;  ///< exposure time (the image's own), mission time
  int uav = 0;
  int width_px = 0;  ///< the camera's; the stored JPEG has this size
  int height_px = 0;
  BlobRef image;
  std::optional<BlobRef> depth;  ///< the depth image paired with it, false-coloured
  double depth_max_m = 10.0;     ///< the colour scale's far end (near is 0)
  std::vector<FrameBox> detections;
  std::vector<FrameBox> tracks;
  std::optional<int> target_id;       ///< the belief the leaves were working on
  std::int64_t target_track_id = -1;  ///< the track last fused into that belief
  bool approaching = false;           ///< an approach leaf flew this tick

  /// The track drawn as the target, or null.
  const FrameBox* TargetTrack() const;
};

nlohmann::json ToJson(const FrameRecord& record);
/// Throws FramesError naming `where` ("trace.jsonl:12") and the missing or bad field.
FrameRecord FrameRecordFromJson(const nlohmann::json& json, const std::string& where);

}  // namespace talon::frames
