#include <gtest/gtest.h>

#include <stdexcept>

#include "perception/metrics/detection_metrics.hpp"
#include "perception/metrics/mot_metrics.hpp"

namespace talon::perception {
namespace {

LabelledBox At(std::int64_t id, double x, double y = 0, int class_id = 0) {
  return {id, cv::Rect2d(x, y, 10, 10), class_id};
}

TEST(EvaluateMot, PerfectTrackingScoresOne) {
  std::vector<MotFrame> frames;
  for (int f = 0; f < 5; ++f) {
    frames.push_back({{At(1, f), At(2, 50 + f)}, {At(7, f), At(9, 50 + f)}});
  }
  const MotMetrics m = EvaluateMot(frames);
  EXPECT_EQ(m.matches, 10);
  EXPECT_EQ(m.id_switches, 0);
  EXPECT_DOUBLE_EQ(m.mota, 1.0);
  EXPECT_DOUBLE_EQ(m.motp, 1.0);
  EXPECT_DOUBLE_EQ(m.idf1, 1.0);
}

TEST(EvaluateMot, CountsSwappedIdsAsTwoSwitchesAndHalvesIdf1) {
  // Two objects over four frames; the tracker swaps their ids from frame 3 on.
  //   frame   1      2      3      4
  //   obj 1   h1     h1     h2     h2
  //   obj 2   h2     h2     h1     h1
  std::vector<MotFrame> frames;
  for (int f = 0; f < 4; ++f) {
    const bool swapped = f >= 2;
    frames.push_back({{At(1, 0), At(2, 50)}, {At(swapped ? 2 : 1, 0), At(swapped ? 1 : 2, 50)}});
  }
  const MotMetrics m = EvaluateMot(frames);
  EXPECT_EQ(m.id_switches, 2);
  EXPECT_DOUBLE_EQ(m.mota, 1.0 - 2.0 / 8.0);
  // Best id map keeps 2 of 4 frames per object: IDTP 4 of 8 + 8.
  EXPECT_EQ(m.idtp, 4);
  EXPECT_DOUBLE_EQ(m.idf1, 0.5);
}

TEST(EvaluateMot, CountsMissesFalsePositivesAndPartialOverlap) {
  // Frame 1: object matched with IoU 80 / 120. Frame 2: missed, a false positive elsewhere.
  const std::vector<MotFrame> frames = {{{At(1, 0)}, {At(5, 2)}}, {{At(1, 0)}, {At(6, 200)}}};
  const MotMetrics m = EvaluateMot(frames);
  EXPECT_EQ(m.matches, 1);
  EXPECT_EQ(m.misses, 1);
  EXPECT_EQ(m.false_positives, 1);
  EXPECT_DOUBLE_EQ(m.mota, 1.0 - 2.0 / 2.0);
  EXPECT_NEAR(m.motp, 80.0 / 120.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.idf1, 2.0 * 1 / (2 + 2));
  EXPECT_THROW(EvaluateMot(frames, 0.0), std::invalid_argument);
}

Detection Scored(double x, double score, int class_id = 0) {
  Detection d;
  d.box_px = cv::Rect2d(x, 0, 10, 10);
  d.score = score;
  d.class_id = class_id;
  return d;
}

TEST(EvaluateDetections, AveragePrecisionMatchesHandComputation) {
  // Two objects; detections ranked 0.9 (hit), 0.8 (miss), 0.7 (hit).
  // Precision at recall 0.5 is 1, at recall 1 is 2/3: AP = 0.5 * 1 + 0.5 * 2/3.
  const std::vector<LabelledImage> images = {
      {{At(1, 0), At(2, 100)}, {Scored(0, 0.9), Scored(300, 0.8), Scored(101, 0.7)}}};
  const DetectionMetrics m = EvaluateDetections(images, 0.5, 0.75);
  ASSERT_EQ(m.average_precision.size(), 1u);
  EXPECT_NEAR(m.average_precision[0], 0.5 + 0.5 * 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.mean_average_precision, m.average_precision[0], 1e-12);
  // At score 0.75: the 0.9 hit and the 0.8 miss.
  EXPECT_EQ(m.true_positives, 1);
  EXPECT_EQ(m.false_positives, 1);
  EXPECT_EQ(m.false_negatives, 1);
  EXPECT_DOUBLE_EQ(m.precision, 0.5);
  EXPECT_DOUBLE_EQ(m.recall, 0.5);
}

TEST(EvaluateDetections, MeanOverClassesAndDuplicatesAreFalsePositives) {
  // Class 0 found perfectly; class 1's object found twice (the second is a duplicate) and
  // one class-1 object missed across two images.
  const std::vector<LabelledImage> images = {
      {{At(1, 0, 0, 0), At(2, 100, 0, 1)},
       {Scored(0, 0.9, 0), Scored(100, 0.8, 1), Scored(101, 0.6, 1)}},
      {{At(3, 0, 0, 1)}, {}}};
  const DetectionMetrics m = EvaluateDetections(images);
  EXPECT_DOUBLE_EQ(m.average_precision[0], 1.0);
  EXPECT_DOUBLE_EQ(m.average_precision[1], 0.5);
  EXPECT_DOUBLE_EQ(m.mean_average_precision, 0.75);
  EXPECT_EQ(m.true_positives, 2);
  EXPECT_EQ(m.false_positives, 1);
  EXPECT_EQ(m.false_negatives, 1);
  EXPECT_THROW(EvaluateDetections(images, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace talon::perception
