#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/viewer/frame_index.hpp"

namespace talon::viewer {

/// The frames as the page embeds them: the records, and their JPEGs as data URIs apart (the
/// page may fetch nothing), each in an element of its own that the page reads when it shows
/// it, so opening the page parses no image.
///   meta: {"file": name, "error": why the sidecar cannot be read or null, "problems": [...],
///    "notes": [...], "frames": [{t, uav, size_px, detections, tracks, target, approaching,
///    "image": k, "depth": k (indices into images), "error": why this frame has no image}]}
struct PageFrames {
  nlohmann::json meta = nullptr;
  std::vector<std::string> images;  ///< "data:image/jpeg;base64,..."
};

/// Never throws on a bad sidecar: the page says what is wrong in its camera panel.
PageFrames FramesForPage(const FrameIndex& index);

}  // namespace talon::viewer
