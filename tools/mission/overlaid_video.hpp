#pragma once

#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "nodes/mission/mission_runtime.hpp"
#include "nodes/platform/platform.hpp"

namespace talon::tools {

/// `talon run --video`: the forward camera of one UAV as an MP4, every frame with what
/// perception made of it drawn on it as the viewer draws it (frames::DrawFrameOverlay).
class OverlaidVideo {
 public:
  /// Throws MissionSetupError when the file cannot be written.
  OverlaidVideo(const std::string& path, double rate_hz, int width_px, int height_px,
                std::vector<std::string> colours);

  /// A frame handed to the mission (SimPlatform::OnImage).
  void OnImage(const nodes::CameraImage& image) { pending_.push_back(image); }
  /// After the runtime's Update: writes the frames it took in, the one it processed last with
  /// its overlay (several in one update leave perception's result of the last alone: the others
  /// go in bare).
  void AfterUpdate(const nodes::MissionRuntime& runtime, int uav);

 private:
  cv::VideoWriter writer_;
  std::vector<std::string> colours_;
  std::vector<nodes::CameraImage> pending_;
};

}  // namespace talon::tools
