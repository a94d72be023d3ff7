#pragma once

#include <deque>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "nodes/mission/mission_runtime.hpp"
#include "nodes/platform/platform.hpp"
#include "tools/frames/frame_record.hpp"
#include "tools/frames/frame_sidecar.hpp"

namespace talon::tools {

/// How many of the forward camera's frames a trace keeps (`talon run --frames-hz ...`).
struct FrameKeeperParams {
  /// Frames kept per second of mission time; 0 keeps none.
  double base_hz = 0.0;
  /// Frames kept per second around an engagement: while an approach leaf flies, the
  /// pre_roll_s before it began (the turn and the alignment) and the post_roll_s after it ended
  /// (the pop, or the miss).
  double engaged_hz = 8.0;
  double pre_roll_s = 2.0;
  double post_roll_s = 2.0;
  /// JPEG quality (1..100) of the colour frames and of the false-coloured depth images.
  int jpeg_quality = 60;
  /// The depth colour scale's far end: the RealSense's useful range.
  double depth_max_m = 10.0;
  /// A depth image pairs with a frame this close in exposure time (as MissionParams'
  /// depth_pairing_s pairs them for perception).
  double depth_pairing_s = 0.1;
};

/// Keeps some of one UAV's forward-camera frames, with what perception made of each, in the
/// trace's frames sidecar. It sees the images as they crossed the Platform (SimPlatform's
/// sinks) and, after each MissionRuntime::Update, the detector's boxes, the tracker's tracks
/// and the target of the frame just processed: the overlay shows what the mission had.
class FrameKeeper {
 public:
  /// `colours` names the detector's colour classes (class_id indexes it).
  FrameKeeper(int uav, const FrameKeeperParams& params, std::vector<std::string> colours,
              frames::FrameSidecarWriter& sidecar);

  /// A frame handed to the mission (SimPlatform::OnImage).
  void OnImage(const nodes::CameraImage& image);
  /// A depth image handed to the mission (SimPlatform::OnDepthImage).
  void OnDepth(const nodes::DepthImage& depth);
  /// After the runtime's Update: the trace records to write (frame records, and once an event
  /// saying the sidecar is full).
  std::vector<nlohmann::json> AfterUpdate(const nodes::MissionRuntime& runtime);

  int kept() const { return kept_; }
  /// Mission time at which frames stopped for the cap, or -1.
  double capped_at_s() const { return capped_at_s_; }

 private:
  /// A frame with what perception made of it, not yet in the sidecar.
  struct Candidate {
    nodes::CameraImage image;
    std::optional<nodes::DepthImage> depth;
    frames::FrameRecord record;
  };
  Candidate Capture(const nodes::CameraImage& image, const nodes::MissionRuntime& runtime) const;
  void Keep(Candidate& candidate, std::vector<nlohmann::json>& records);

  int uav_;
  FrameKeeperParams params_;
  std::vector<std::string> colours_;
  frames::FrameSidecarWriter& sidecar_;
  std::vector<nodes::CameraImage> pending_;
  std::deque<nodes::DepthImage> depths_;
  std::deque<Candidate> pre_roll_;
  double next_base_s_ = 0.0;
  double next_engaged_s_ = 0.0;
  double last_engaged_s_ = -1.0;
  bool was_engaged_ = false;
  int kept_ = 0;
  double capped_at_s_ = -1.0;
};

}  // namespace talon::tools
