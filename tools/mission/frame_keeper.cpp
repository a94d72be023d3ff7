#include "tools/mission/frame_keeper.hpp"

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "tools/frames/frame_overlay.hpp"
#include "tools/mission/perception_record.hpp"

namespace talon::tools {
namespace {

std::vector<unsigned char> Jpeg(const cv::Mat& image_bgr, int quality) {
  std::vector<unsigned char> bytes;
  cv::imencode(".jpg", image_bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, quality});
  return bytes;
}

// The next time on a grid of `period_s` after t_s (frames come at 30 Hz, not on the grid).
double NextOnGrid(double next_s, double t_s, double period_s) {
  while (next_s <= t_s + 1e-9)
    next_s += period_s;
  return next_s;
}

}  // namespace

FrameKeeper::FrameKeeper(int uav, const FrameKeeperParams& params, std::vector<std::string> colours,
                         frames::FrameSidecarWriter& sidecar)
    : uav_(uav), params_(params), colours_(std::move(colours)), sidecar_(sidecar) {}

void FrameKeeper::OnImage(const nodes::CameraImage& image) {
  pending_.push_back(image);
}

void FrameKeeper::OnDepth(const nodes::DepthImage& depth) {
  depths_.push_back(depth);
  if (depths_.size() > 4) depths_.pop_front();
}

FrameKeeper::Candidate FrameKeeper::Capture(const nodes::CameraImage& image,
                                            const nodes::MissionRuntime& runtime) const {
  Candidate candidate{image, std::nullopt, {}};
  const nodes::DepthImage* nearest = nullptr;
  for (const nodes::DepthImage& depth : depths_) {
    const double gap_s = std::abs(depth.time_s - image.time_s);
    if (gap_s <= params_.depth_pairing_s &&
        (nearest == nullptr || gap_s < std::abs(nearest->time_s - image.time_s))) {
      nearest = &depth;
    }
  }
  if (nearest != nullptr) candidate.depth = *nearest;
  candidate.record = PerceptionRecord(image, uav_, runtime, colours_);
  candidate.record.depth_max_m = params_.depth_max_m;
  return candidate;
}

void FrameKeeper::Keep(Candidate& candidate, std::vector<nlohmann::json>& records) {
  if (sidecar_.full()) return;
  const std::optional<frames::BlobRef> image =
      sidecar_.Append(Jpeg(candidate.image.image_bgr, params_.jpeg_quality));
  std::optional<frames::BlobRef> depth;
  if (image && candidate.depth) {
    depth = sidecar_.Append(
        Jpeg(frames::FalseColourDepth(candidate.depth->depth_m, params_.depth_max_m),
             params_.jpeg_quality));
  }
  if (image) {
    candidate.record.image = *image;
    candidate.record.depth = depth;
    records.push_back(frames::ToJson(candidate.record));
    ++kept_;
  }
  if (sidecar_.full() && capped_at_s_ < 0.0) {
    capped_at_s_ = candidate.record.t_s;
    char text[160];
    std::snprintf(text, sizeof text,
                  "frames stopped: the sidecar reached its cap of %.1f MB (--frames-max-mb), "
                  "%d frames kept",
                  static_cast<double>(sidecar_.bytes_written()) / 1e6, kept_);
    records.push_back({{"type", "event"},
                       {"t", std::round(candidate.record.t_s * 1000.0) / 1000.0},
                       {"kind", "frames_capped"},
                       {"uav", uav_},
                       {"text", text}});
  }
}

std::vector<nlohmann::json> FrameKeeper::AfterUpdate(const nodes::MissionRuntime& runtime) {
  std::vector<nlohmann::json> records;
  if (pending_.empty()) return records;
  // Several images in one update leave perception's result of the last alone.
  const nodes::CameraImage image = pending_.back();
  pending_.clear();
  if (params_.base_hz <= 0.0 || sidecar_.full() || !IsLatestFrame(image, runtime)) {
    return records;
  }
  const double t_s = image.time_s;
  const bool engaged = runtime.context().approaching();
  if (engaged) last_engaged_s_ = t_s;
  const bool in_window =
      engaged || (last_engaged_s_ >= 0.0 && t_s - last_engaged_s_ <= params_.post_roll_s);
  if (engaged && !was_engaged_) {
    for (Candidate& earlier : pre_roll_) {
      if (t_s - earlier.record.t_s <= params_.pre_roll_s) Keep(earlier, records);
    }
    pre_roll_.clear();
  }
  was_engaged_ = engaged;
  const bool base_due = t_s + 1e-9 >= next_base_s_;
  const bool engaged_due = params_.engaged_hz > 0.0 && t_s + 1e-9 >= next_engaged_s_;
  if (engaged_due) next_engaged_s_ = NextOnGrid(next_engaged_s_, t_s, 1.0 / params_.engaged_hz);
  if (base_due) next_base_s_ = NextOnGrid(next_base_s_, t_s, 1.0 / params_.base_hz);
  if (base_due || (in_window && engaged_due)) {
    Candidate candidate = Capture(image, runtime);
    Keep(candidate, records);
  } else if (engaged_due && params_.pre_roll_s > 0.0) {
    // Kept as it is (the image is shared, not copied) until an engagement needs it.
    pre_roll_.push_back(Capture(image, runtime));
    while (!pre_roll_.empty() && t_s - pre_roll_.front().record.t_s > params_.pre_roll_s)
      pre_roll_.pop_front();
  }
  return records;
}

}  // namespace talon::tools
