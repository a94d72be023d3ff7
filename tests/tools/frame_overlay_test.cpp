// The overlay drawn on a kept frame (tools/frames/frame_overlay.hpp): a known box lands on
// known pixels, and the target is told apart.
#include "tools/frames/frame_overlay.hpp"

#include <gtest/gtest.h>

namespace talon::frames {
namespace {

cv::Vec3b At(const cv::Mat& image, int u, int v) {
  return image.at<cv::Vec3b>(v, u);
}

TEST(FrameOverlay, DetectionBoxOutlinesThePixelsItSpans) {
  // Given a detection spanning pixel centres 100..139 x 50..79 (edges 99.5..139.5, 49.5..79.5)
  FrameRecord record;
  record.width_px = 200;
  record.height_px = 120;
  record.detections.push_back({cv::Rect2d(99.5, 49.5, 40, 30), "green", 0.9, -1, false});
  cv::Mat image(120, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  // When the overlay is drawn
  DrawFrameOverlay(record, image);
  // Then its outline is on those pixels' border in the detection's colour, and not beside it
  const cv::Vec3b green(60, 220, 60);
  EXPECT_EQ(At(image, 100, 60), green);  // left edge
  EXPECT_EQ(At(image, 139, 60), green);  // right edge
  EXPECT_EQ(At(image, 120, 50), green);  // top edge
  EXPECT_EQ(At(image, 120, 79), green);  // bottom edge
  EXPECT_EQ(At(image, 99, 60), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(At(image, 140, 60), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(At(image, 120, 65), cv::Vec3b(0, 0, 0));  // inside stays the camera's
}

TEST(FrameOverlay, TargetTrackIsMagentaOtherTracksTheirColour) {
  FrameRecord record;
  record.width_px = 200;
  record.height_px = 120;
  record.tracks.push_back({cv::Rect2d(19.5, 39.5, 20, 20), "red", 0.8, 4, true});
  record.tracks.push_back({cv::Rect2d(119.5, 39.5, 20, 20), "red", 0.8, 5, true});
  record.target_id = 2;
  record.target_track_id = 5;
  cv::Mat image(120, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  DrawFrameOverlay(record, image);
  // Track boxes are drawn 2 px outside the pixels they span: 20..39 becomes 18..41.
  EXPECT_EQ(At(image, 18, 50), cv::Vec3b(40, 40, 230));   // track 4, red
  EXPECT_EQ(At(image, 118, 50), cv::Vec3b(255, 0, 255));  // track 5, the target
  EXPECT_EQ(At(image, 130, 50), cv::Vec3b(0, 0, 0));
}

TEST(FrameOverlay, DepthIsBlackWhereNothingWasMeasured) {
  cv::Mat depth(2, 2, CV_32FC1, cv::Scalar(0.0f));
  depth.at<float>(0, 1) = 1.0f;
  depth.at<float>(1, 1) = 9.0f;
  const cv::Mat coloured = FalseColourDepth(depth, 10.0);
  EXPECT_EQ(At(coloured, 0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_NE(At(coloured, 1, 0), cv::Vec3b(0, 0, 0));
  EXPECT_NE(At(coloured, 1, 0), At(coloured, 1, 1));  // near and far differ
}

}  // namespace
}  // namespace talon::frames
