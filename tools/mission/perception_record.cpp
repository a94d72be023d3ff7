#include "tools/mission/perception_record.hpp"

#include <cmath>

namespace talon::tools {

frames::FrameRecord PerceptionRecord(const nodes::CameraImage& image, int uav,
                                     const nodes::MissionRuntime& runtime,
                                     const std::vector<std::string>& colours) {
  frames::FrameRecord record;
  record.t_s = image.time_s;
  record.uav = uav;
  record.width_px = image.image_bgr.cols;
  record.height_px = image.image_bgr.rows;
  const auto colour_of = [&colours](int class_id) {
    return class_id >= 0 && class_id < static_cast<int>(colours.size()) ? colours[class_id]
                                                                        : std::string();
  };
  for (const perception::Detection& detection : runtime.pipeline().detections()) {
    record.detections.push_back(
        {detection.box_px, colour_of(detection.class_id), detection.score, -1, false});
  }
  for (const perception::BoxTrack& track : runtime.pipeline().tracker().tracks()) {
    record.tracks.push_back(
        {track.box_px, colour_of(track.class_id), track.score, track.id, track.confirmed});
  }
  const nodes::MissionContext& mission = runtime.context();
  record.target_id = mission.current_target();
  if (record.target_id) {
    for (const nodes::BelievedBalloon& belief : mission.world_model().balloons()) {
      if (belief.id == *record.target_id) record.target_track_id = belief.track_id;
    }
  }
  record.approaching = mission.approaching();
  return record;
}

bool IsLatestFrame(const nodes::CameraImage& image, const nodes::MissionRuntime& runtime) {
  return std::abs(runtime.context().last_frame_time_s() - image.time_s) <= 1e-9;
}

}  // namespace talon::tools
