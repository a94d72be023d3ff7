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
/// With `talon view --frames-dir DIR` the JPEGs are files DIR/k.jpg instead, which the page
/// loads from its own folder (meta "images_dir": DIR relative to the page), and `images` is
/// empty: a small page for a long mission, which needs DIR beside it.
struct PageFrames {
  nlohmann::json meta = nullptr;
  std::vector<std::string> images;  ///< "data:image/jpeg;base64,..."
};

/// Where the JPEGs go instead of the page: `dir` on disk, `url` the same relative to the page.
struct FramesDir {
  std::string dir;
  std::string url;
};

/// Never throws on a bad sidecar: the page says what is wrong in its camera panel. Throws
/// std::runtime_error naming the file when a JPEG cannot be written into `files->dir`.
PageFrames FramesForPage(const FrameIndex& index, const FramesDir* files = nullptr);

}  // namespace talon::viewer
