#include "control/guidance/yaw_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace talon::control {
namespace {

TEST(YawController, ProportionalInsideTheLimit) {
  const YawController yaw{2.0, 1.0};
  EXPECT_NEAR(yaw.Command(0.0, 0.2), 0.4, 1e-12);
  EXPECT_NEAR(yaw.Command(0.2, 0.0), -0.4, 1e-12);
}

TEST(YawController, SaturatesAtTheLimit) {
  const YawController yaw{2.0, 1.0};
  EXPECT_DOUBLE_EQ(yaw.Command(0.0, 1.5), 1.0);
  EXPECT_DOUBLE_EQ(yaw.Command(0.0, -1.5), -1.0);
}

TEST(YawController, TurnsTheShortWayAcrossPi) {
  const YawController yaw{1.0, 10.0};
  // From 170 to -170 degrees is +20 degrees, not -340.
  const double from = 170.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(yaw.Command(from, -from), 20.0 * std::numbers::pi / 180.0, 1e-12);
}

TEST(YawController, RejectsBadGainAndNaN) {
  EXPECT_THROW((YawController{0.0, 1.0}).Validate(), std::invalid_argument);
  EXPECT_THROW((YawController{1.0, -1.0}).Validate(), std::invalid_argument);
  EXPECT_THROW((YawController{}).Command(std::nan(""), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace talon::control
