#include "nodes/mission/range_fusion.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vector>

namespace talon::nodes {
namespace {

// The camera sits at (1, 2, 3), turned 30 degrees about world z and 10 about its own x; an
// estimate's ray points a little right and up of the axis, its box spans (280..320, 180..220).
Eigen::Isometry3d CameraPose_WC() {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = (Eigen::AngleAxisd(0.5236, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(0.1745, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  X_WC.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
  return X_WC;
}

perception::BalloonEstimate VisionEstimate(const Eigen::Isometry3d& X_WC) {
  perception::BalloonEstimate estimate;
  estimate.track_id = 3;
  estimate.confirmed = true;
  estimate.box_px = cv::Rect2d(280.0, 180.0, 40.0, 40.0);
  estimate.o_CT = Eigen::Vector3d(0.1, -0.05, 1.0).normalized();
  estimate.range_m = 6.0;
  estimate.range_sigma_m = 0.8;
  estimate.p_CT = estimate.range_m * estimate.o_CT;
  estimate.p_WT = X_WC * estimate.p_CT;
  return estimate;
}

RangeReading Reading(double time_s, double x_px, double y_px, double range_m) {
  RangeReading reading;
  reading.time_s = time_s;
  reading.pixel = Eigen::Vector2d(x_px, y_px);
  reading.range_m = range_m;
  return reading;
}

constexpr double kImageTime_s = 10.0;
constexpr double kPairing_s = 0.05;

TEST(FuseRangeReadings, ReadingInsideTheBoxSetsRangeToReadingPlusRadius) {
  // Given a reading of 4 m inside the box 0.01 s from the image, then the centre is
  // 4 + 0.45 / 2 m along the estimate's ray and p_WT = X_WC * p_CT; sigma from the depth
  // model max(0.01, 0.002 * 4^2).
  const perception::BalloonLocaliserParams localiser;
  const Eigen::Isometry3d X_WC = CameraPose_WC();
  std::vector<perception::BalloonEstimate> estimates{VisionEstimate(X_WC)};
  const Eigen::Vector3d o_CT = estimates[0].o_CT;
  const int fused = FuseRangeReadings({Reading(kImageTime_s + 0.01, 300.0, 200.0, 4.0)},
                                      kImageTime_s, kPairing_s, localiser, X_WC, estimates);
  EXPECT_EQ(fused, 1);
  const perception::BalloonEstimate& estimate = estimates[0];
  EXPECT_TRUE(estimate.depth_fused);
  EXPECT_DOUBLE_EQ(estimate.range_m, 4.225);
  EXPECT_LT((estimate.p_CT - 4.225 * o_CT).norm(), 1e-12);
  EXPECT_LT((estimate.p_WT - X_WC * (4.225 * o_CT)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(estimate.range_sigma_m, 0.032);
}

TEST(FuseRangeReadings, ReadingOnTheBoxEdgeCounts) {
  const perception::BalloonLocaliserParams localiser;
  const Eigen::Isometry3d X_WC = CameraPose_WC();
  std::vector<perception::BalloonEstimate> estimates{VisionEstimate(X_WC)};
  EXPECT_EQ(FuseRangeReadings({Reading(kImageTime_s, 320.0, 180.0, 5.0)}, kImageTime_s, kPairing_s,
                              localiser, X_WC, estimates),
            1);
  EXPECT_DOUBLE_EQ(estimates[0].range_m, 5.225);
}

TEST(FuseRangeReadings, NearestInTimeOfSeveralReadingsWins) {
  const perception::BalloonLocaliserParams localiser;
  const Eigen::Isometry3d X_WC = CameraPose_WC();
  std::vector<perception::BalloonEstimate> estimates{VisionEstimate(X_WC)};
  FuseRangeReadings({Reading(kImageTime_s - 0.04, 300.0, 200.0, 5.0),
                     Reading(kImageTime_s + 0.01, 290.0, 210.0, 3.0),
                     Reading(kImageTime_s + 0.03, 300.0, 200.0, 7.0)},
                    kImageTime_s, kPairing_s, localiser, X_WC, estimates);
  EXPECT_DOUBLE_EQ(estimates[0].range_m, 3.225);
}

/// The estimate is left exactly as vision made it.
void ExpectUnchanged(const std::vector<RangeReading>& readings, const char* what) {
  const perception::BalloonLocaliserParams localiser;
  const Eigen::Isometry3d X_WC = CameraPose_WC();
  const perception::BalloonEstimate before = VisionEstimate(X_WC);
  std::vector<perception::BalloonEstimate> estimates{before};
  EXPECT_EQ(FuseRangeReadings(readings, kImageTime_s, kPairing_s, localiser, X_WC, estimates), 0)
      << what;
  EXPECT_FALSE(estimates[0].depth_fused) << what;
  EXPECT_EQ(estimates[0].range_m, before.range_m) << what;
  EXPECT_EQ(estimates[0].range_sigma_m, before.range_sigma_m) << what;
  EXPECT_EQ(estimates[0].p_CT, before.p_CT) << what;
  EXPECT_EQ(estimates[0].p_WT, before.p_WT) << what;
}

TEST(FuseRangeReadings, ReadingOutsideTheBoxIsIgnored) {
  ExpectUnchanged({Reading(kImageTime_s, 279.0, 200.0, 4.0)}, "left of the box");
  ExpectUnchanged({Reading(kImageTime_s, 300.0, 221.0, 4.0)}, "below the box");
}

TEST(FuseRangeReadings, ReadingOutOfTimeIsIgnored) {
  ExpectUnchanged({Reading(kImageTime_s + 0.06, 300.0, 200.0, 4.0)}, "after the pairing window");
  ExpectUnchanged({Reading(kImageTime_s - 0.06, 300.0, 200.0, 4.0)}, "before the pairing window");
}

TEST(FuseRangeReadings, ReadingOutOfTheTrustedSpanIsIgnored) {
  // The localiser trusts 0.2 to 12 m.
  ExpectUnchanged({Reading(kImageTime_s, 300.0, 200.0, 12.5)}, "beyond max_depth_m");
  ExpectUnchanged({Reading(kImageTime_s, 300.0, 200.0, 0.1)}, "under min_depth_m");
}

TEST(FuseRangeReadings, EachEstimateTakesOnlyAReadingInItsOwnBox) {
  const perception::BalloonLocaliserParams localiser;
  const Eigen::Isometry3d X_WC = CameraPose_WC();
  perception::BalloonEstimate other = VisionEstimate(X_WC);
  other.box_px = cv::Rect2d(500.0, 100.0, 30.0, 30.0);
  std::vector<perception::BalloonEstimate> estimates{VisionEstimate(X_WC), other};
  EXPECT_EQ(FuseRangeReadings({Reading(kImageTime_s, 300.0, 200.0, 4.0)}, kImageTime_s, kPairing_s,
                              localiser, X_WC, estimates),
            1);
  EXPECT_TRUE(estimates[0].depth_fused);
  EXPECT_FALSE(estimates[1].depth_fused);
  EXPECT_DOUBLE_EQ(estimates[1].range_m, 6.0);
}

}  // namespace
}  // namespace talon::nodes
