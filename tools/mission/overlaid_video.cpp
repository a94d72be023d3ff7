#include "tools/mission/overlaid_video.hpp"

#include "tools/frames/frame_overlay.hpp"
#include "tools/mission/mission_run.hpp"
#include "tools/mission/perception_record.hpp"

namespace talon::tools {

OverlaidVideo::OverlaidVideo(const std::string& path, double rate_hz, int width_px, int height_px,
                             std::vector<std::string> colours)
    : colours_(std::move(colours)) {
  writer_.open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), rate_hz,
               cv::Size(width_px, height_px));
  if (!writer_.isOpened()) {
    throw MissionSetupError("cannot write the video to '" + path +
                            "' (an .mp4 path in a writable folder?)");
  }
}

void OverlaidVideo::AfterUpdate(const nodes::MissionRuntime& runtime, int uav) {
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    const nodes::CameraImage& image = pending_[i];
    if (i + 1 == pending_.size() && IsLatestFrame(image, runtime)) {
      // A copy: the mission's image is shared with perception and the frames kept.
      cv::Mat annotated = image.image_bgr.clone();
      frames::DrawFrameOverlay(PerceptionRecord(image, uav, runtime, colours_), annotated);
      writer_.write(annotated);
    } else {
      writer_.write(image.image_bgr);
    }
  }
  pending_.clear();
}

}  // namespace talon::tools
