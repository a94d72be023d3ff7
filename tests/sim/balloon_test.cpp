#include "sim/balloon.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace talon::sim {
namespace {

constexpr double kG = 9.81;

// The balloon's own ODE world (no gravity: the balloon applies its own).
class BalloonWorld : public ::testing::Test {
 protected:
  void SetUp() override {
    dInitODE2(0);
    world_ = dWorldCreate();
  }
  void TearDown() override { dWorldDestroy(world_); }
  dWorldID world_ = nullptr;
};

// Closed form for the pole and sphere about the pole's foot: inertia (rod plus solid sphere,
// as ODE's mass functions model them), the gravity torque per radian that opposes the
// spring (an inverted pendulum), and the damped natural frequency.
double AnalyticDampedFrequency_rad_s(const BalloonSpec& b) {
  const double L = b.pole_length_m();
  const double r = b.radius_m();
  const double rp = b.pole_radius_m;
  const double I = b.pole_mass_kg * (3 * rp * rp + L * L) / 12 + b.pole_mass_kg * L * L / 4 +
                   0.4 * b.balloon_mass_kg * r * r + b.balloon_mass_kg * (L + r) * (L + r);
  const double k =
      b.stiffness_Nm_per_rad - kG * (b.pole_mass_kg * L / 2 + b.balloon_mass_kg * (L + r));
  const double zeta = b.damping_Nms_per_rad / (2 * std::sqrt(k * I));
  return std::sqrt(k / I) * std::sqrt(1 - zeta * zeta);
}

// Upward zero crossings of the sway angle, interpolated between steps.
std::vector<double> UpwardCrossings(Balloon& balloon, dWorldID world, double dt_s,
                                    double duration_s, bool second_axis) {
  std::vector<double> crossings;
  double previous = 0.0;
  for (int n = 1; n * dt_s <= duration_s; ++n) {
    balloon.ApplyForces(Eigen::Vector3d::Zero(), 1.225);
    dWorldStep(world, dt_s);
    const double angle = second_axis ? balloon.SwayAngle2_rad() : balloon.SwayAngle1_rad();
    if (n > 1 && previous < 0.0 && angle >= 0.0) {
      crossings.push_back((n - 1 + previous / (previous - angle)) * dt_s);
    }
    previous = angle;
  }
  return crossings;
}

void Kick(Balloon& balloon, const Eigen::Vector3d& w_W) {
  // A pure rotation about the foot: v of the body's origin is w x r.
  const dReal* p = dBodyGetPosition(balloon.body());
  const Eigen::Vector3d r(p[0] - balloon.p_W_base().x(), p[1] - balloon.p_W_base().y(), p[2]);
  const Eigen::Vector3d v = w_W.cross(r);
  dBodySetAngularVel(balloon.body(), w_W.x(), w_W.y(), w_W.z());
  dBodySetLinearVel(balloon.body(), v.x(), v.y(), v.z());
}

TEST_F(BalloonWorld, SwayFrequencyMatchesSpringAndInertia) {
  for (const double dt_s : {0.001, 0.002, 0.004}) {
    for (const bool second_axis : {false, true}) {
      // given the default balloon on its pole, nudged into a small sway in still air
      BalloonSpec spec;
      spec.p_W_base = {10, 10};
      Balloon balloon(world_, spec, dt_s);
      Kick(balloon, second_axis ? Eigen::Vector3d(0, 0.02, 0) : Eigen::Vector3d(0.02, 0, 0));
      // when it sways for 40 s
      const std::vector<double> t = UpwardCrossings(balloon, world_, dt_s, 40.0, second_axis);
      ASSERT_GE(t.size(), 10u);
      // then its frequency is the analytic one within 0.1 %
      const double period_s = (t.back() - t.front()) / (t.size() - 1);
      const double measured = 2 * M_PI / period_s;
      const double analytic = AnalyticDampedFrequency_rad_s(spec);
      std::printf("dt %.3f s axis %d: sway %.6f rad/s, analytic %.6f rad/s, error %.4f %%\n", dt_s,
                  second_axis ? 2 : 1, measured, analytic, 100 * (measured - analytic) / analytic);
      EXPECT_NEAR(measured / analytic, 1.0, 1e-3);
    }
  }
}

TEST_F(BalloonWorld, SwayDecaysAtTheDampingRatio) {
  BalloonSpec spec;
  spec.damping_Nms_per_rad = 1.0;
  Balloon balloon(world_, spec, 0.002);
  Kick(balloon, Eigen::Vector3d(0.05, 0, 0));
  // Record the peaks of the sway.
  std::vector<double> peaks;
  double a0 = 0.0, a1 = 0.0;
  for (int n = 0; n < 10000; ++n) {
    balloon.ApplyForces(Eigen::Vector3d::Zero(), 1.225);
    dWorldStep(world_, 0.002);
    const double a2 = balloon.SwayAngle1_rad();
    if (n > 2 && a1 > a0 && a1 >= a2 && a1 > 0) peaks.push_back(a1);
    a0 = a1;
    a1 = a2;
  }
  ASSERT_GE(peaks.size(), 3u);
  // log decrement between successive peaks: 2 pi zeta / sqrt(1 - zeta^2)
  const double L = spec.pole_length_m(), r = spec.radius_m();
  const double I = spec.pole_mass_kg * L * L / 3 + 0.4 * spec.balloon_mass_kg * r * r +
                   spec.balloon_mass_kg * (L + r) * (L + r);
  const double k =
      spec.stiffness_Nm_per_rad - kG * (spec.pole_mass_kg * L / 2 + spec.balloon_mass_kg * (L + r));
  const double zeta = spec.damping_Nms_per_rad / (2 * std::sqrt(k * I));
  const double decrement = std::log(peaks[0] / peaks[1]);
  EXPECT_NEAR(decrement, 2 * M_PI * zeta / std::sqrt(1 - zeta * zeta), 0.02);
}

TEST_F(BalloonWorld, SteadyWindLeansThePoleByDragOverStiffness) {
  // given a steady 5 m/s wind along x, when the sway has died out
  BalloonSpec spec;
  spec.damping_Nms_per_rad = 2.0;
  Balloon balloon(world_, spec, 0.002);
  for (int n = 0; n < 20000; ++n) {
    balloon.ApplyForces(Eigen::Vector3d(5, 0, 0), 1.225);
    dWorldStep(world_, 0.002);
  }
  // then the lean balances the torques about the foot, lever arms shortened by cos(theta):
  //   k theta - g (m_p L / 2 + m_s h) sin(theta) = (F_sphere h + F_pole L / 2) cos(theta)
  const double L = spec.pole_length_m();
  const double f_sphere =
      0.5 * 1.225 * spec.drag_coefficient * M_PI * spec.radius_m() * spec.radius_m() * 25.0;
  const double f_pole = 0.5 * 1.225 * 1.2 * L * 2 * spec.pole_radius_m * 25.0;
  const double gravity_Nm = kG * (spec.pole_mass_kg * L / 2 + spec.balloon_mass_kg * spec.height_m);
  const double drag_Nm = f_sphere * spec.height_m + f_pole * L / 2;
  double theta = 0.0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    theta = (drag_Nm * std::cos(theta) + gravity_Nm * std::sin(theta)) / spec.stiffness_Nm_per_rad;
  }
  // the balloon leans downwind (+x)
  const Eigen::Vector3d lean = balloon.p_WT() - balloon.p_W_base();
  EXPECT_NEAR(std::atan2(lean.x(), lean.z()), theta, 0.01 * theta);
  EXPECT_NEAR(std::abs(balloon.SwayAngle2_rad()), theta, 0.01 * theta);
}

TEST_F(BalloonWorld, PopRemovesTheSphereAndKeepsThePoleStanding) {
  BalloonSpec spec;
  Balloon balloon(world_, spec, 0.002);
  balloon.Pop();
  EXPECT_TRUE(balloon.popped());
  EXPECT_FALSE(dGeomIsEnabled(balloon.sphere()));
  for (int n = 0; n < 5000; ++n) {
    balloon.ApplyForces(Eigen::Vector3d(3, 0, 0), 1.225);
    dWorldStep(world_, 0.002);
  }
  EXPECT_GT(balloon.p_W_pole_top().z(), 0.99 * spec.pole_length_m());
}

}  // namespace
}  // namespace talon::sim
