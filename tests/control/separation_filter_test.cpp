#include "control/team/separation_filter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

namespace talon::control {
namespace {

UavState At(const Eigen::Vector3d& p_WB) {
  UavState state;
  state.p_WB = p_WB;
  return state;
}

VelocityCommand Velocity(double x, double y, double z) {
  VelocityCommand c;
  c.v_WB = {x, y, z};
  return c;
}

Neighbour Reported(int id, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                   double time_s = 0.0) {
  return Neighbour{id, p_W, v_W, time_s};
}

void ExpectVelocity(const VelocityCommand& c, const Eigen::Vector3d& expected) {
  EXPECT_NEAR((c.v_WB - expected).norm(), 0.0, 1e-12)
      << "got (" << c.v_WB.x() << ", " << c.v_WB.y() << ", " << c.v_WB.z() << ")";
}

// Defaults: separation 5 m, horizon 2 s, so the cap is 0.25 m/s per metre of gap.
const SeparationFilter kFilter{SeparationFilter::Params{}};

TEST(SeparationFilter, LeavesAUavFlyingAwayUnchanged) {
  // given a neighbour 3 m east, inside separation, and a command west faster than escape
  VelocityCommand command = Velocity(-2, 0.5, 0);
  command.yaw_rate_rad_s = 0.4;
  const auto result =
      kFilter.Filter(At({0, 0, 5}), 0.0, command, {Reported(7, {3, 0, 5}, {0, 0, 0})});
  ExpectVelocity(result.command, {-2, 0.5, 0});
  EXPECT_EQ(result.command.yaw_rate_rad_s, 0.4);
  EXPECT_FALSE(result.acted);
  EXPECT_EQ(result.nearest_id, 7);
  EXPECT_NEAR(result.nearest_distance_m, 3.0, 1e-12);
}

TEST(SeparationFilter, IgnoresNeighboursBeyondInfluence) {
  const auto result = kFilter.Filter(At({0, 0, 5}), 0.0, Velocity(2, 0, 0),
                                     {Reported(1, {15.5, 0, 5}, {-2, 0, 0})});
  ExpectVelocity(result.command, {2, 0, 0});
  EXPECT_FALSE(result.acted);
  EXPECT_EQ(result.nearest_id, -1);
}

TEST(SeparationFilter, CapsClosingAtHalfTheGapOverTheHorizon) {
  // given a neighbour hovering 6 m east and a command 1 m/s east, 1.5 m/s north
  const auto result =
      kFilter.Filter(At({0, 0, 5}), 0.0, Velocity(1, 1.5, 0), {Reported(2, {6, 0, 5}, {0, 0, 0})});
  // then closing is capped at 0.5 * (6 - 5) / 2 = 0.25 and the northward part is kept; the cap
  // took 0.75 of 1.8 m/s, less than half, so there is no sidestep
  ExpectVelocity(result.command, {0.25, 1.5, 0});
  EXPECT_TRUE(result.acted);
}

TEST(SeparationFilter, CreditsTheNeighboursOwnSpeedAway) {
  // given a neighbour 6 m east flying east at 1 m/s: the gap opens by 1 m/s from its side
  const auto result =
      kFilter.Filter(At({0, 0, 5}), 0.0, Velocity(2, 0, 0), {Reported(2, {6, 0, 5}, {1, 0, 0})});
  ExpectVelocity(result.command, {0.25 + 1.0, 0, 0});
}

TEST(SeparationFilter, InsideSeparationTheCommandMovesApart) {
  // given a hover command 2 m from a hovering neighbour: cap 0.5 * (2 - 5) / 2 = -0.75
  auto result =
      kFilter.Filter(At({0, 0, 5}), 0.0, Velocity(0, 0, 0), {Reported(3, {2, 0, 5}, {0, 0, 0})});
  ExpectVelocity(result.command, {-0.75, 0, 0});
  EXPECT_TRUE(result.acted);
  // and 0.5 m apart the push, 0.5 * 4.5 / 2, is limited to the escape speed
  result =
      kFilter.Filter(At({0, 0, 5}), 0.0, Velocity(0, 0, 0), {Reported(3, {0.5, 0, 5}, {0, 0, 0})});
  ExpectVelocity(result.command, {-1.0, 0, 0});
}

TEST(SeparationFilter, AppliesTheAvoidanceAlongTheThreeDimensionalLine) {
  // given a neighbour 3 m straight above: pushed down at 0.5 * (3 - 5) / 2, no sidestep
  const auto result =
      kFilter.Filter(At({0, 0, 5}), 0.0, Velocity(0, 0, 0), {Reported(3, {0, 0, 8}, {0, 0, 0})});
  ExpectVelocity(result.command, {0, 0, -0.5});
}

TEST(SeparationFilter, VeersRightWhenTheCapTakesMostOfAHeadOnCommand) {
  // given a neighbour 5.5 m east flying west and a command east at 2 m/s: cap 0.125, the
  // neighbour's approach is not credited, so 1.875 of 2 m/s is taken
  const auto result =
      kFilter.Filter(At({0, 0, 5}), 0.0, Velocity(2, 0, 0), {Reported(4, {5.5, 0, 5}, {-2, 0, 0})});
  // then it veers right of east, to the south, by the sidestep speed
  ExpectVelocity(result.command, {0.125, -0.5, 0});
}

TEST(SeparationFilter, TakesTheNearestPointOfTheNeighboursPathSinceItsReport) {
  // given a report 1 s old of a neighbour 5 m east flying west at 1 m/s: it may be 4 m off now
  auto result = kFilter.Filter(At({0, 0, 5}), 10.0, Velocity(0, 0, 0),
                               {Reported(5, {5, 0, 5}, {-1, 0, 0}, 9.0)});
  EXPECT_NEAR(result.nearest_distance_m, 4.0, 1e-12);
  // and a report 10 s old is carried only max_report_age_s = 3 s: 5 - 3 = 2 m
  result = kFilter.Filter(At({0, 0, 5}), 10.0, Velocity(0, 0, 0),
                          {Reported(5, {5, 0, 5}, {-1, 0, 0}, 0.0)});
  EXPECT_NEAR(result.nearest_distance_m, 2.0, 1e-12);
  // flying away it may as well have stopped where it was: 2 m, not the 3 m it would be now
  result = kFilter.Filter(At({0, 0, 5}), 10.0, Velocity(0, 0, 0),
                          {Reported(5, {2, 0, 5}, {1, 0, 0}, 9.0)});
  EXPECT_NEAR(result.nearest_distance_m, 2.0, 1e-12);
  // flying past, the path's nearest point: 3 m south of us, crossing x = 0 within the age
  result = kFilter.Filter(At({0, 0, 5}), 10.0, Velocity(0, 0, 0),
                          {Reported(5, {-2, -3, 5}, {2, 0, 0}, 8.0)});
  EXPECT_NEAR(result.nearest_distance_m, 3.0, 1e-12);
}

TEST(SeparationFilter, CreditsANeighboursSpeedAwayOnlyAsFarAsItsReportIsFresh) {
  // as CreditsTheNeighboursOwnSpeedAway, the report 1 s old (half the horizon): half the
  // 1 m/s credited, and the gap from where it was, 6 m, less the 1 m stale margin (the cap
  // took more than half of the command head-on: it veers right, south, too)
  auto result = kFilter.Filter(At({0, 0, 5}), 10.0, Velocity(2, 0, 0),
                               {Reported(2, {6, 0, 5}, {1, 0, 0}, 9.0)});
  ExpectVelocity(result.command, {0.0 + 0.5, -0.5, 0});
  // and 2 s old, nothing
  result = kFilter.Filter(At({0, 0, 5}), 10.0, Velocity(2, 0, 0),
                          {Reported(2, {6, 0, 5}, {1, 0, 0}, 8.0)});
  ExpectVelocity(result.command, {0, -0.5, 0});
}

TEST(SeparationFilter, AnOldReportKeepsAWiderGapBeforeClosingButPushesNoHarder) {
  // given a neighbour hovering 6.5 m east by a report 1 s old, and a command east: the gap is
  // 1.5 m, less the stale margin of 1 m per second of age, so the cap is 0.5 * 0.5 / 2
  auto result = kFilter.Filter(At({0, 0, 5}), 10.0, Velocity(1, 0, 0),
                               {Reported(6, {6.5, 0, 5}, {0, 0, 0}, 9.0)});
  EXPECT_NEAR(result.command.v_WB.x(), 0.125, 1e-12);
  // a report 2 s old takes the whole gap: no closing, but no pushing apart either,
  result = kFilter.Filter(At({0, 0, 5}), 10.0, Velocity(1, 0, 0),
                          {Reported(6, {6.5, 0, 5}, {0, 0, 0}, 8.0)});
  EXPECT_NEAR(result.command.v_WB.x(), 0.0, 1e-12);
  result = kFilter.Filter(At({0, 0, 5}), 10.0, Velocity(0, 0, 0),
                          {Reported(6, {6.5, 0, 5}, {0, 0, 0}, 8.0)});
  ExpectVelocity(result.command, {0, 0, 0});
  // inside separation it moves apart as fast as for a fresh report (0.5 * (3 - 5) / 2),
  result = kFilter.Filter(At({0, 0, 5}), 10.0, Velocity(0, 0, 0),
                          {Reported(6, {3, 0, 5}, {0, 0, 0}, 8.0)});
  ExpectVelocity(result.command, {-0.5, 0, 0});
  // and a neighbour whose mission is over costs no margin, however old its report.
  Neighbour landed = Reported(6, {6.5, 0, 5}, {0, 0, 0}, 0.0);
  landed.mission_over = true;
  result = kFilter.Filter(At({0, 0, 5}), 10.0, Velocity(1, 0, 0), {landed});
  EXPECT_NEAR(result.command.v_WB.x(), 0.375, 1e-12);
}

TEST(SeparationFilter, ReportsTheNearestNeighbour) {
  const auto result =
      kFilter.Filter(At({0, 0, 5}), 0.0, Velocity(0, 0, 0),
                     {Reported(1, {10, 0, 5}, {0, 0, 0}), Reported(2, {0, -7, 5}, {0, 0, 0}),
                      Reported(3, {0, 12, 5}, {0, 0, 0})});
  EXPECT_EQ(result.nearest_id, 2);
  EXPECT_NEAR(result.nearest_distance_m, 7.0, 1e-12);
}

TEST(SeparationFilter, RejectsBadParametersAndInputs) {
  const auto with = [](auto change) {
    SeparationFilter::Params p;
    change(p);
    return p;
  };
  using P = SeparationFilter::Params;
  EXPECT_THROW(SeparationFilter(with([](P& p) { p.separation_m = 0.0; })), std::invalid_argument);
  EXPECT_THROW(SeparationFilter(with([](P& p) { p.horizon_s = std::nan(""); })),
               std::invalid_argument);
  EXPECT_THROW(SeparationFilter(with([](P& p) { p.influence_m = 4.0; })), std::invalid_argument);
  EXPECT_THROW(SeparationFilter(with([](P& p) { p.escape_speed_m_s = -1.0; })),
               std::invalid_argument);
  EXPECT_THROW(SeparationFilter(with([](P& p) { p.sidestep_speed_m_s = 0.0; })),
               std::invalid_argument);
  EXPECT_THROW(SeparationFilter(with(
                   [](P& p) { p.max_report_age_s = std::numeric_limits<double>::infinity(); })),
               std::invalid_argument);
  EXPECT_THROW(SeparationFilter(with([](P& p) { p.stale_margin_m_s = -0.1; })),
               std::invalid_argument);
  EXPECT_NO_THROW(SeparationFilter(with([](P& p) { p.stale_margin_m_s = 0.0; })));
  const double nan = std::nan("");
  EXPECT_THROW(kFilter.Filter(At({nan, 0, 0}), 0.0, Velocity(0, 0, 0), {}), std::invalid_argument);
  EXPECT_THROW(kFilter.Filter(At({0, 0, 0}), nan, Velocity(0, 0, 0), {}), std::invalid_argument);
  EXPECT_THROW(kFilter.Filter(At({0, 0, 0}), 0.0, Velocity(0, nan, 0), {}), std::invalid_argument);
  EXPECT_THROW(
      kFilter.Filter(At({0, 0, 0}), 0.0, Velocity(0, 0, 0), {Reported(1, {1, 0, 0}, {nan, 0, 0})}),
      std::invalid_argument);
}

// A team on simulated time: each UAV wants a constant velocity, runs the filter on the
// others' reports delayed by kReportDelay_s, and its velocity follows the command at once.
struct Flight {
  std::vector<Eigen::Vector3d> start_W;
  std::vector<Eigen::Vector3d> end_W;
  double min_distance_m = std::numeric_limits<double>::infinity();
};

constexpr double kDt_s = 0.05;
constexpr double kReportDelay_s = 0.2;

// What UAV i wants to fly at time_s.
using Wants = std::function<Eigen::Vector3d(size_t i, double time_s)>;

Flight Fly(const std::vector<Eigen::Vector3d>& start_W, const Wants& wants, double duration_s,
           double report_delay_s = kReportDelay_s) {
  const size_t n = start_W.size();
  std::vector<Eigen::Vector3d> want_W(n);
  for (size_t i = 0; i < n; ++i)
    want_W[i] = wants(i, 0.0);
  const int delay_steps = static_cast<int>(std::lround(report_delay_s / kDt_s));
  std::vector<UavState> uavs(n);
  for (size_t i = 0; i < n; ++i) {
    uavs[i].p_WB = start_W[i];
    uavs[i].v_WB = want_W[i];
  }
  // reports.front() is what the others hear now: each UAV's state delay_steps ago.
  std::deque<std::vector<Neighbour>> reports;
  const auto snapshot = [&](double time_s) {
    std::vector<Neighbour> now;
    for (size_t i = 0; i < n; ++i) {
      now.push_back(Neighbour{static_cast<int>(i), uavs[i].p_WB, uavs[i].v_WB, time_s});
    }
    return now;
  };
  for (int k = 0; k <= delay_steps; ++k)
    reports.push_back(snapshot(0.0));
  Flight flight;
  flight.start_W = start_W;
  const int steps = static_cast<int>(std::lround(duration_s / kDt_s));
  for (int step = 0; step < steps; ++step) {
    const double time_s = step * kDt_s;
    std::vector<VelocityCommand> commands(n);
    for (size_t i = 0; i < n; ++i) {
      std::vector<Neighbour> others;
      for (const Neighbour& r : reports.front()) {
        if (r.id != static_cast<int>(i)) others.push_back(r);
      }
      VelocityCommand want;
      want.v_WB = wants(i, time_s);
      commands[i] = kFilter.Filter(uavs[i], time_s, want, others).command;
    }
    for (size_t i = 0; i < n; ++i) {
      uavs[i].v_WB = commands[i].v_WB;
      uavs[i].p_WB += kDt_s * uavs[i].v_WB;
    }
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = i + 1; j < n; ++j) {
        flight.min_distance_m =
            std::min(flight.min_distance_m, (uavs[i].p_WB - uavs[j].p_WB).norm());
      }
    }
    reports.pop_front();
    reports.push_back(snapshot(time_s + kDt_s));
  }
  for (const auto& uav : uavs)
    flight.end_W.push_back(uav.p_WB);
  return flight;
}

Flight Fly(const std::vector<Eigen::Vector3d>& start_W, const std::vector<Eigen::Vector3d>& want_W,
           double duration_s, double report_delay_s = kReportDelay_s) {
  return Fly(
      start_W, [&](size_t i, double) { return want_W[i]; }, duration_s, report_delay_s);
}

// Three UAVs 20 m from the origin at 120 degrees, each wanting to fly through it at 2 m/s:
// their starts and wanted velocities.
std::pair<std::vector<Eigen::Vector3d>, std::vector<Eigen::Vector3d>> ThreeThroughTheOrigin() {
  std::vector<Eigen::Vector3d> start_W;
  std::vector<Eigen::Vector3d> want_W;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 3.0;
    const Eigen::Vector3d out(std::cos(a), std::sin(a), 0.0);
    start_W.push_back(20.0 * out + Eigen::Vector3d(0, 0, 5));
    want_W.push_back(-2.0 * out);
  }
  return {start_W, want_W};
}

TEST(SeparationFilter, HeadOnPairKeepsApartAndPasses) {
  // given two UAVs 40 m apart on one line flying at each other at 2 m/s
  const Flight flight = Fly({{-20, 0, 5}, {20, 0, 5}}, {{2, 0, 0}, {-2, 0, 0}}, 40.0);
  // then they never come within 3 m, and each ends beyond the other's start
  EXPECT_GE(flight.min_distance_m, 3.0);
  EXPECT_GT(flight.end_W[0].x(), 20.0);
  EXPECT_LT(flight.end_W[1].x(), -20.0);
}

TEST(SeparationFilter, RightAngleCrossingKeepsApartAndBothGetThrough) {
  const Flight flight = Fly({{-20, 0, 5}, {0, -20, 5}}, {{2, 0, 0}, {0, 2, 0}}, 40.0);
  EXPECT_GE(flight.min_distance_m, 3.0);
  EXPECT_GT(flight.end_W[0].x(), 20.0);
  EXPECT_GT(flight.end_W[1].y(), 20.0);
}

TEST(SeparationFilter, ThreeConvergingOnOnePointKeepApartAndGetThrough) {
  // given three UAVs 20 m from the origin at 120 degrees, each flying through it at 2 m/s
  const auto [start_W, want_W] = ThreeThroughTheOrigin();
  const Flight flight = Fly(start_W, want_W, 60.0);
  EXPECT_GE(flight.min_distance_m, 3.0);
  // then each has crossed to the far side of the origin
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d out = (start_W[i] - Eigen::Vector3d(0, 0, 5)).normalized();
    EXPECT_LT(out.dot(flight.end_W[i]), -20.0) << "UAV " << i;
  }
}

// The late radio of the team scenario: every report 2 s old when heard.
TEST(SeparationFilter, OnALateRadioHeadOnCrossingAndThreeWaysKeepApart) {
  const Flight head_on = Fly({{-20, 0, 5}, {20, 0, 5}}, {{2, 0, 0}, {-2, 0, 0}}, 40.0, 2.0);
  EXPECT_GE(head_on.min_distance_m, 3.0);
  EXPECT_GT(head_on.end_W[0].x(), 20.0);
  const Flight crossing = Fly({{-20, 0, 5}, {0, -20, 5}}, {{2, 0, 0}, {0, 2, 0}}, 40.0, 2.0);
  EXPECT_GE(crossing.min_distance_m, 3.0);
  const auto [start_W, want_W] = ThreeThroughTheOrigin();
  const Flight three = Fly(start_W, want_W, 60.0, 2.0);
  EXPECT_GE(three.min_distance_m, 3.0);
}

TEST(SeparationFilter, OnALateRadioANeighbourTurningTowardUsIsKeptOff) {
  // Seed 1 of the late-radio team scenario: UAV 2 sweeps east at 1.6 m/s; UAV 1, done with a
  // balloon 5 m to the side, turns toward UAV 2's lane at 2 m/s to look back at it. Each
  // hears the other 2 s late, so neither knows of the turn until it is well under way.
  const Wants wants = [](size_t i, double time_s) -> Eigen::Vector3d {
    if (i == 0) return {1.6, 0, 0};
    return time_s < 6.0 ? Eigen::Vector3d(0, 0, 0) : Eigen::Vector3d(0, -2.0, 0);
  };
  const Flight flight = Fly({{-10, 0, 4}, {2, 7, 4}}, wants, 20.0, 2.0);
  EXPECT_GE(flight.min_distance_m, 3.0);
  // and both get on: UAV 0 past the crossing, UAV 1 across the lane
  EXPECT_GT(flight.end_W[0].x(), 10.0);
  EXPECT_LT(flight.end_W[1].y(), -3.0);
}

}  // namespace
}  // namespace talon::control
