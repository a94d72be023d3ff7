#include "control/guidance/go_to_point.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace talon::control {
namespace {

TEST(GoToPointVelocity, SpeedIsTheBrakingLimitedClosedForm) {
  // Given a goal at distance d along a diagonal, when the vehicle asks for a velocity,
  // then it points at the goal with speed min(v_max, sqrt(2 a d)).
  const double v_max_m_s = 2.0;
  const double a_max_m_s2 = 1.0;
  const Eigen::Vector3d p_WB(1.0, -2.0, 3.0);
  const Eigen::Vector3d direction = Eigen::Vector3d(3.0, 4.0, -1.0).normalized();
  for (const double d_m : {0.01, 0.5, 1.0, 1.99, 2.0, 2.01, 5.0, 40.0}) {
    const Eigen::Vector3d v_WB =
        GoToPointVelocity_W(p_WB, p_WB + d_m * direction, v_max_m_s, a_max_m_s2);
    const double expected_m_s = std::min(v_max_m_s, std::sqrt(2.0 * a_max_m_s2 * d_m));
    EXPECT_NEAR(v_WB.norm(), expected_m_s, 1e-12) << "d = " << d_m;
    EXPECT_NEAR(v_WB.normalized().dot(direction), 1.0, 1e-12) << "d = " << d_m;
  }
}

TEST(GoToPointVelocity, BrakingBranchScalesWithAcceleration) {
  // Inside the braking distance the speed is sqrt(2 a d): four times a gives twice the speed.
  const Eigen::Vector3d goal(0.5, 0.0, 0.0);
  const double slow = GoToPointVelocity_W(Eigen::Vector3d::Zero(), goal, 10.0, 0.5).norm();
  const double fast = GoToPointVelocity_W(Eigen::Vector3d::Zero(), goal, 10.0, 2.0).norm();
  EXPECT_NEAR(slow, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(fast, 2.0 * slow, 1e-12);
}

TEST(GoToPointVelocity, ZeroAtTheGoal) {
  const Eigen::Vector3d p(4.0, 5.0, 6.0);
  EXPECT_EQ(GoToPointVelocity_W(p, p, 2.0, 1.0), Eigen::Vector3d::Zero());
}

TEST(GoToPointVelocity, ThrowsOnBadLimitsOrPoints) {
  const Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const Eigen::Vector3d goal(1.0, 0.0, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(GoToPointVelocity_W(p, goal, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(GoToPointVelocity_W(p, goal, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(GoToPointVelocity_W(p, goal, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(GoToPointVelocity_W(p, goal, 1.0, -2.0), std::invalid_argument);
  EXPECT_THROW(GoToPointVelocity_W(p, goal, nan, 1.0), std::invalid_argument);
  EXPECT_THROW(GoToPointVelocity_W(Eigen::Vector3d(nan, 0.0, 0.0), goal, 1.0, 1.0),
               std::invalid_argument);
  EXPECT_THROW(GoToPointVelocity_W(p, Eigen::Vector3d(0.0, nan, 0.0), 1.0, 1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace talon::control
