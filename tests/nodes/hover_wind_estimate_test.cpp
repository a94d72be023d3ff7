// HoverWindEstimate: the wind direction from the hover tilt, against the geometry of a
// tilted thrust axis.
#include "nodes/mission/hover_wind_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace talon::nodes {
namespace {

PoseEstimate Hovering(double tilt_rad, double tilt_toward_rad, double speed_m_s = 0.0) {
  PoseEstimate pose;
  // Tilting about the horizontal axis perpendicular to tilt_toward leans the thrust axis
  // toward tilt_toward by tilt_rad.
  const Eigen::Vector3d axis(-std::sin(tilt_toward_rad), std::cos(tilt_toward_rad), 0.0);
  pose.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(tilt_rad, axis));
  pose.v_WB = Eigen::Vector3d(speed_m_s, 0.0, 0.0);
  return pose;
}

TEST(HoverWindEstimate, ThrustLeaningUpwindGivesTheOppositeDirectionAsDownwind) {
  HoverWindEstimate wind;
  // Leaning 2 degrees toward 30 degrees (the wind comes from there) for 10 s at 50 Hz.
  const double toward_rad = 30.0 * M_PI / 180.0;
  for (int i = 0; i < 500; ++i)
    wind.Update(Hovering(2.0 * M_PI / 180.0, toward_rad), 0.02);
  const auto downwind = wind.downwind_W();
  ASSERT_TRUE(downwind.has_value());
  EXPECT_NEAR(downwind->x(), -std::cos(toward_rad), 1e-9);
  EXPECT_NEAR(downwind->y(), -std::sin(toward_rad), 1e-9);
  // The mean tilt converges to sin(2 deg) along the lean (exponential average of a constant).
  EXPECT_NEAR(wind.mean_tilt_W().norm(),
              std::sin(2.0 * M_PI / 180.0) * (1.0 - std::exp(-10.0 / 8.0)), 2e-4);
}

TEST(HoverWindEstimate, TooLittleTiltOrTooShortAHoverTellsNothing) {
  HoverWindEstimate calm;
  for (int i = 0; i < 1000; ++i)
    calm.Update(Hovering(0.3 * M_PI / 180.0, 0.0), 0.02);
  EXPECT_FALSE(calm.downwind_W().has_value());  // 0.3 deg is IMU bias, not wind

  HoverWindEstimate brief;
  for (int i = 0; i < 100; ++i)
    brief.Update(Hovering(3.0 * M_PI / 180.0, 0.0), 0.02);
  EXPECT_FALSE(brief.downwind_W().has_value());  // 2 s of hover is not enough
}

TEST(HoverWindEstimate, MovingSidewaysDoesNotCount) {
  HoverWindEstimate wind;
  // Accelerating at 2 m/s tilts the vehicle too; none of it may be taken for wind.
  for (int i = 0; i < 1000; ++i)
    wind.Update(Hovering(5.0 * M_PI / 180.0, 0.0, 2.0), 0.02);
  EXPECT_EQ(wind.observed_s(), 0.0);
  EXPECT_FALSE(wind.downwind_W().has_value());
}

}  // namespace
}  // namespace talon::nodes
