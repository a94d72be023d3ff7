#pragma once

#include <string>
#include <vector>

#include "nodes/mission/mission_runtime.hpp"
#include "nodes/platform/platform.hpp"
#include "tools/frames/frame_record.hpp"

namespace talon::tools {

/// What the mission made of `image`, the frame its runtime processed last: the detector's
/// boxes, the tracker's tracks, the target the leaves work on and the track last fused into it,
/// and whether an approach flew. `colours` names the detector's classes (class_id indexes it).
/// Blob references are left for the caller. Call it right after the runtime's Update that took
/// the image in.
frames::FrameRecord PerceptionRecord(const nodes::CameraImage& image, int uav,
                                     const nodes::MissionRuntime& runtime,
                                     const std::vector<std::string>& colours);

/// True when `image` is the frame the runtime processed last (its perception is still there).
bool IsLatestFrame(const nodes::CameraImage& image, const nodes::MissionRuntime& runtime);

}  // namespace talon::tools
