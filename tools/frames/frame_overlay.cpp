#include "tools/frames/frame_overlay.hpp"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace talon::frames {
namespace {

const cv::Scalar kTargetBgr(255, 0, 255);
const cv::Scalar kTentativeBgr(160, 160, 160);

// The pixels whose centres the box spans: a box [x, x + w] in edge coordinates covers pixel
// centres x + 0.5 .. x + w - 0.5.
cv::Rect PixelsOf(const cv::Rect2d& box_px) {
  const int u0 = static_cast<int>(std::lround(box_px.x + 0.5));
  const int v0 = static_cast<int>(std::lround(box_px.y + 0.5));
  const int u1 = static_cast<int>(std::lround(box_px.x + box_px.width - 0.5));
  const int v1 = static_cast<int>(std::lround(box_px.y + box_px.height - 0.5));
  return {u0, v0, std::max(1, u1 - u0 + 1), std::max(1, v1 - v0 + 1)};
}

void Label(cv::Mat& image, const cv::Rect& box, const std::string& text, const cv::Scalar& bgr,
           bool above) {
  const int y = above ? std::max(10, box.y - 3) : std::min(image.rows - 2, box.br().y + 11);
  cv::putText(image, text, {box.x, y}, cv::FONT_HERSHEY_SIMPLEX, 0.38, cv::Scalar(0, 0, 0), 3,
              cv::LINE_AA);
  cv::putText(image, text, {box.x, y}, cv::FONT_HERSHEY_SIMPLEX, 0.38, bgr, 1, cv::LINE_AA);
}

std::string Fixed(const char* format, double value) {
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

cv::Scalar OverlayColour(const std::string& name) {
  if (name == "red") return {40, 40, 230};
  if (name == "green") return {60, 220, 60};
  if (name == "white") return {255, 255, 255};
  if (name == "blue") return {230, 120, 30};
  if (name == "yellow") return {0, 230, 230};
  return {0, 200, 255};  // a colour class of a mission's own: orange
}

void DrawFrameOverlay(const FrameRecord& record, cv::Mat& image_bgr) {
  for (const FrameBox& detection : record.detections) {
    const cv::Rect pixels = PixelsOf(detection.box_px);
    const cv::Scalar bgr = OverlayColour(detection.colour);
    // cv::rectangle's corners are the outermost pixels drawn.
    cv::rectangle(image_bgr, pixels.tl(), pixels.br() - cv::Point(1, 1), bgr, 1);
    Label(image_bgr, pixels, Fixed("%.2f", detection.score), bgr, false);
  }
  const FrameBox* target = record.TargetTrack();
  for (const FrameBox& track : record.tracks) {
    const cv::Rect pixels = PixelsOf(track.box_px);
    const bool is_target = &track == target;
    const cv::Scalar bgr = is_target         ? kTargetBgr
                           : track.confirmed ? OverlayColour(track.colour)
                                             : kTentativeBgr;
    const cv::Rect outer(pixels.x - 2, pixels.y - 2, pixels.width + 4, pixels.height + 4);
    cv::rectangle(image_bgr, outer.tl(), outer.br() - cv::Point(1, 1), bgr, is_target ? 3 : 2);
    std::string text = "#" + std::to_string(track.track_id);
    if (is_target) text = "target " + std::to_string(*record.target_id) + " " + text;
    Label(image_bgr, outer, text, bgr, true);
  }
}

cv::Mat FalseColourDepth(const cv::Mat& depth_m, double max_m) {
  cv::Mat scaled;
  // Near is hot: 255 at 0 m, 0 at max_m.
  depth_m.convertTo(scaled, CV_8U, -255.0 / max_m, 255.0);
  cv::Mat coloured;
  cv::applyColorMap(scaled, coloured, cv::COLORMAP_TURBO);
  coloured.setTo(cv::Scalar(0, 0, 0), depth_m <= 0.0f);
  return coloured;
}

}  // namespace talon::frames
