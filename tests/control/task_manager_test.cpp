#include "control/team/task_manager.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace talon::control {
namespace {

// The MBZIRC search volume: the 100 x 40 m arena less 5 m, three UAVs starting side by side
// in the take-off zone near x = 7.
const ConvexPolygon kSearchArea = ConvexPolygon::Box({5, 5}, {95, 35});
const std::vector<Eigen::Vector2d> kStarts = {{7, 16}, {7, 20}, {7, 24}};

UavReport Report(int uav, double t_s, Eigen::Vector2d p_W) {
  UavReport report;
  report.uav_id = uav;
  report.time_s = t_s;
  report.p_W = {p_W.x(), p_W.y(), 4.0};
  return report;
}

// UAV uav reports itself searching along y_m from x = 5 to x_end_m at 2 m/s.
void SweepAlong(TaskManager& manager, int uav, double x_end_m, double y_m) {
  for (double x = 5.0; x <= x_end_m; x += 0.5) {
    UavReport report = Report(uav, x / 2.0, {x, y_m});
    report.searching = true;
    manager.Receive(report);
  }
}

const MemberStatus& StatusOf(const TeamState& state, int uav) {
  return state.members.at(uav);
}

std::optional<ClaimDecision> ClaimOf(const TeamState& state, int uav) {
  for (const ClaimDecision& claim : state.claims) {
    if (claim.uav_id == uav) return claim;
  }
  return std::nullopt;
}

TEST(TaskManagerTest, ThreeUavsGetThreeStripsAlongTheLanesNearestFirst) {
  const TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  const TeamState state = manager.State(0.0);
  ASSERT_EQ(state.members.size(), 3u);
  // Strips 90 x 10 m: y in [5, 15], [15, 25], [25, 35]; the UAV starting lowest takes the lowest.
  for (int k = 0; k < 3; ++k) {
    const ConvexPolygon& area = StatusOf(state, k).assignment->area;
    EXPECT_NEAR(area.Area_m2(), 900.0, 1.0) << k;
    EXPECT_NEAR(area.Centroid_W().y(), 10.0 + 10.0 * k, 0.1) << k;
    EXPECT_NEAR(area.Centroid_W().x(), 50.0, 0.1) << k;
  }
}

TEST(TaskManagerTest, BadParametersAreNamedBeforeTheCoverageGridIsBuiltFromThem) {
  TaskManager::Params zero_cell;
  zero_cell.coverage_cell_m = 0.0;
  try {
    TaskManager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, zero_cell);
    FAIL() << "a zero coverage cell was accepted";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("coverage_cell_m"), std::string::npos) << error.what();
  }
}

TEST(TaskManagerTest, OfTwoClaimsOnOneBalloonTheFirstHeardWins) {
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  UavReport first = Report(0, 10.0, {30, 12});
  first.claim = ClaimRequest{1, {40, 15, 3}};
  UavReport second = Report(1, 10.0, {30, 20});
  second.claim = ClaimRequest{1, {40.8, 15.5, 3.2}};  // the same balloon, seen from elsewhere
  manager.Receive(first);
  manager.Receive(second);
  const TeamState state = manager.State(10.1);
  ASSERT_TRUE(ClaimOf(state, 0).has_value());
  EXPECT_TRUE(ClaimOf(state, 0)->granted);
  ASSERT_TRUE(ClaimOf(state, 1).has_value());
  EXPECT_FALSE(ClaimOf(state, 1)->granted);
  EXPECT_EQ(manager.counters().claims_granted, 1);
  EXPECT_EQ(manager.counters().claims_refused, 1);
}

TEST(TaskManagerTest, ClaimsOnDifferentBalloonsAreBothGranted) {
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  UavReport first = Report(0, 10.0, {30, 12});
  first.claim = ClaimRequest{1, {40, 10, 3}};
  UavReport second = Report(1, 10.0, {30, 20});
  second.claim = ClaimRequest{1, {40, 20, 3}};  // 10 m away: another balloon
  manager.Receive(first);
  manager.Receive(second);
  const TeamState state = manager.State(10.1);
  EXPECT_TRUE(ClaimOf(state, 0)->granted);
  EXPECT_TRUE(ClaimOf(state, 1)->granted);
}

TEST(TaskManagerTest, AReleasedClaimFreesTheBalloonAndAPopKeepsItTaken) {
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  UavReport holder = Report(0, 10.0, {30, 12});
  holder.claim = ClaimRequest{1, {40, 15, 3}};
  manager.Receive(holder);
  manager.Receive(Report(0, 10.2, {30, 12}));  // no claim: released
  UavReport other = Report(1, 10.3, {30, 20});
  other.claim = ClaimRequest{4, {40, 15, 3}};
  manager.Receive(other);
  EXPECT_TRUE(ClaimOf(manager.State(10.4), 1)->granted);

  UavReport popper = Report(1, 11.0, {38, 15});
  popper.popped_W = {{40, 15, 3}};
  manager.Receive(popper);  // popped, and the claim released with it
  UavReport late = Report(2, 11.5, {30, 30});
  late.claim = ClaimRequest{1, {40.5, 15, 3}};
  manager.Receive(late);
  EXPECT_FALSE(ClaimOf(manager.State(11.6), 2)->granted);
  EXPECT_EQ(manager.State(11.6).popped_W.size(), 1u);
}

TEST(TaskManagerTest, PopsReportedTwiceAreOneBalloon) {
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  UavReport a = Report(0, 5.0, {30, 12});
  a.popped_W = {{40, 15, 3}};
  UavReport b = Report(1, 5.0, {30, 20});
  b.popped_W = {{40.6, 15.3, 3.1}, {60, 30, 3}};
  manager.Receive(a);
  manager.Receive(b);
  EXPECT_EQ(manager.State(5.1).popped_W.size(), 2u);
}

TEST(TaskManagerTest, SightingsOfOneBalloonFromTwoUavsAreOneAndAreBroadcast) {
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  UavReport a = Report(0, 5.0, {30, 12});
  a.sighted_W = {{40, 15, 3}};
  UavReport b = Report(1, 5.0, {30, 20});
  b.sighted_W = {{41.5, 16, 3.2}, {60, 30, 3}};
  manager.Receive(a);
  manager.Receive(b);
  const TeamState state = manager.State(5.1);
  ASSERT_EQ(state.sighted_W.size(), 2u);
  EXPECT_EQ(state.sighted_W[0], Eigen::Vector3d(40, 15, 3)) << "the first report stands";
  EXPECT_TRUE(state.popped_W.empty()) << "a sighting is not a pop";
}

TEST(TaskManagerTest, AUavDoneHelpsTheOneWithMostLeftFromTheFarSide) {
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  // UAV 1 has swept its strip (y 15..25) up to x = 40; UAV 2 all of its own (y 25..35).
  SweepAlong(manager, 1, 40.0, 20.0);
  SweepAlong(manager, 2, 95.0, 30.0);
  // UAV 0 is done at the east end of its strip: it gets the east part of what UAV 1 has left
  // (x from 45 to 95), split at the bisector of the two UAVs (x = 65 for UAVs at x = 40 and 90).
  UavReport done = Report(0, 50.0, {90, 20});
  done.area_done_id = StatusOf(manager.State(0), 0).assignment->id;
  manager.Receive(done);
  const Assignment help = *StatusOf(manager.State(50.1), 0).assignment;
  EXPECT_EQ(manager.counters().helps, 1);
  EXPECT_NEAR(help.area.ExtentAlong(Eigen::Vector2d::UnitX())[0], 65.0, 1e-6);
  EXPECT_NEAR(help.area.ExtentAlong(Eigen::Vector2d::UnitX())[1], 95.0, 1e-6);
  EXPECT_NEAR(help.area.Centroid_W().y(), 20.0, 0.5);
}

TEST(TaskManagerTest, TwoUavsDoneAtOneEndOfAStripAreNotBothSentToHelpThere) {
  // Seed 2 of the late-radio team scenario: UAVs 0 and 2, done with their strips near x = 95,
  // were both given the east end of UAV 1's strip, each split against UAV 1 alone, and
  // collided sweeping it together.
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  SweepAlong(manager, 1, 40.0, 20.0);  // UAV 1 at x = 40 of its strip, y 15..25
  SweepAlong(manager, 2, 95.0, 30.0);  // UAV 2 all of its own
  const Eigen::Vector2d p0_W(94, 12), p1_W(40, 20), p2_W(92, 28);
  UavReport first_done = Report(0, 50.0, p0_W);
  first_done.area_done_id = StatusOf(manager.State(0), 0).assignment->id;
  manager.Receive(first_done);
  const Assignment help0 = *StatusOf(manager.State(50.1), 0).assignment;
  UavReport second_done = Report(2, 50.5, p2_W);
  second_done.area_done_id = StatusOf(manager.State(0), 2).assignment->id;
  manager.Receive(second_done);
  const Assignment help2 = *StatusOf(manager.State(51), 2).assignment;
  // UAV 0 takes the east part of UAV 1's rest, cut at the bisector of the two;
  EXPECT_NEAR(help0.area.Centroid_W().y(), 20.0, 0.5);
  EXPECT_NEAR(help0.area.ExtentAlong(Eigen::Vector2d::UnitX())[1], 95.0, 1e-6);
  for (const Eigen::Vector2d& corner : help0.area.corners_W())
    EXPECT_LE((corner - p0_W).norm(), (corner - p1_W).norm() + 1e-6);
  // UAV 2, also at the east end, is not sent there: UAV 0's lent area is not split again, and
  // what UAV 1 kept, split between UAV 1 and UAV 2, leaves UAV 2 less than
  // min_handover_area_m2. It sweeps its own cell again, nothing in common with UAV 0's part.
  EXPECT_EQ(manager.counters().helps, 1);
  EXPECT_NEAR(help2.area.Area_m2(), 900.0, 1e-6);
  EXPECT_NEAR(help2.area.Centroid_W().y(), 30.0, 1e-6);
  std::optional<ConvexPolygon> common = help2.area;
  for (const HalfPlane& edge : help0.area.EdgeHalfPlanes()) {
    if (common) common = common->Clip(edge);
  }
  EXPECT_LT(common ? common->Area_m2() : 0.0, 1.0);
}

TEST(TaskManagerTest, AUavDoneBesideTheOwnerSweepsItsOwnCellAgain) {
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  SweepAlong(manager, 1, 40.0, 20.0);
  SweepAlong(manager, 2, 95.0, 30.0);
  // UAV 0 is done 12 m from UAV 1, closer than min_help_distance_m (15 m): halving UAV 1's
  // rest between them would start both sweeping at the line between them.
  const Assignment own = *StatusOf(manager.State(0), 0).assignment;
  UavReport done = Report(0, 50.0, {50, 14});
  done.area_done_id = own.id;
  manager.Receive(done);
  const Assignment next = *StatusOf(manager.State(50.1), 0).assignment;
  EXPECT_EQ(manager.counters().helps, 0);
  EXPECT_NEAR(next.area.Area_m2(), own.area.Area_m2(), 1e-9);
  EXPECT_NEAR(next.area.Centroid_W().y(), own.area.Centroid_W().y(), 1e-9);
}

TEST(TaskManagerTest, ASweptAreaIsFollowedByTheSameCellAgainWhenAllIsSwept) {
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  for (int k = 1; k < 3; ++k)
    SweepAlong(manager, k, 95.0, 10.0 + 10.0 * k);
  const Assignment first = *StatusOf(manager.State(0), 0).assignment;
  UavReport done = Report(0, 60.0, {90, 10});
  done.area_done_id = first.id;
  manager.Receive(done);
  const Assignment next = *StatusOf(manager.State(60.1), 0).assignment;
  EXPECT_NE(next.id, first.id);
  EXPECT_NEAR(next.area.Area_m2(), first.area.Area_m2(), 1e-9);
}

TEST(TaskManagerTest, ASilentUavFailsAndItsUnsweptAreaAndClaimGoToTheOthers) {
  TaskManager::Params params;
  params.silence_timeout_s = 2.0;
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, params);
  // UAV 1 sweeps the western half of its strip (y 15..25) and claims a balloon, then falls
  // silent; the others keep reporting.
  for (double x = 5.0; x <= 50.0; x += 0.5) {
    UavReport report = Report(1, x / 2.0, {x, 20});
    report.searching = true;
    report.claim = ClaimRequest{1, {52, 20, 3}};
    manager.Receive(report);
  }
  EXPECT_TRUE(ClaimOf(manager.State(25.0), 1)->granted);
  for (double t = 25.0; t <= 28.0; t += 0.2) {
    manager.Receive(Report(0, t, {20, 10}));
    manager.Receive(Report(2, t, {80, 30}));
    manager.Update(t);
  }
  EXPECT_FALSE(manager.alive(1));
  const TeamState state = manager.State(28.0);
  EXPECT_FALSE(StatusOf(state, 1).alive);
  EXPECT_FALSE(ClaimOf(state, 1).has_value());
  EXPECT_EQ(manager.counters().failures_detected, 1);
  EXPECT_GE(manager.counters().handovers, 1);

  // The unswept east of strip 1 (x beyond 55, swept to x = 50 seen 5 m ahead) is now queued:
  // UAV 2, at x = 80, inherits its eastern part after its own strip.
  UavReport done = Report(2, 28.2, {80, 30});
  done.area_done_id = StatusOf(state, 2).assignment->id;
  manager.Receive(done);
  const Assignment inherited = *StatusOf(manager.State(28.3), 2).assignment;
  EXPECT_GT(inherited.area.Centroid_W().x(), 55.0);
  EXPECT_NEAR(inherited.area.Centroid_W().y(), 20.0, 0.5);
  EXPECT_FALSE(inherited.area.Contains({30.0, 20.0}));

  // Heard again, healthy (its radio was out): it rejoins as one done with its area, and takes
  // back what waits in another's queue, its own strip's east.
  manager.Receive(Report(1, 29.0, {50, 20}));
  EXPECT_TRUE(manager.alive(1));
  EXPECT_EQ(manager.counters().rejoins, 1);
  EXPECT_TRUE(StatusOf(manager.State(29.1), 1).assignment.has_value());
}

TEST(TaskManagerTest, ARejoiningUavsHelpIsSplitFromWhereItIsNowNotWhereItFellSilent) {
  TaskManager::Params params;
  params.silence_timeout_s = 2.0;
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, params);
  SweepAlong(manager, 1, 50.0, 20.0);
  for (double t = 25.0; t <= 28.0; t += 0.2) {
    manager.Receive(Report(0, t, {20, 10}));
    manager.Receive(Report(2, t, {80, 30}));
    manager.Update(t);
  }
  ASSERT_FALSE(manager.alive(1));
  // UAV 2, done, inherits the unswept east of strip 1: a rejoining UAV 1 must help another.
  UavReport done = Report(2, 28.2, {80, 30});
  done.area_done_id = StatusOf(manager.State(28.0), 2).assignment->id;
  manager.Receive(done);
  // It flew on east unheard. Heard again at x = 93, it helps UAV 0 (most left) with the east
  // of strip 0 beyond their bisector (x about 56); split from x = 50, where it fell silent, it
  // would have been given from x = 35.
  manager.Receive(Report(1, 29.0, {93, 16}));
  ASSERT_TRUE(manager.alive(1));
  const Assignment help = *StatusOf(manager.State(29.1), 1).assignment;
  EXPECT_GT(help.area.ExtentAlong(Eigen::Vector2d::UnitX())[0], 50.0)
      << "split from x = 50, where it fell silent";
  EXPECT_TRUE(help.area.Contains({90.0, help.area.Centroid_W().y()}));
}

TEST(TaskManagerTest, AUavThatSaidItWasUnhealthyStaysFailed) {
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  UavReport sick = Report(1, 3.0, {30, 20});
  sick.healthy = false;
  manager.Receive(sick);
  manager.Receive(Report(1, 3.2, {30, 20}));
  EXPECT_FALSE(manager.alive(1));
  EXPECT_EQ(manager.counters().rejoins, 0);
}

TEST(TaskManagerTest, ALateRadioIsNotASilentOne) {
  // Every report arrives 2.5 s after it was sent, longer than silence_timeout_s (2 s): silence
  // counts from arrivals.
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  for (double t = 2.5; t <= 60.0; t += 0.2) {
    for (int uav = 0; uav < 3; ++uav)
      manager.Receive(Report(uav, t - 2.5, {20.0 + 20.0 * uav, 20}), t);
    manager.Update(t);
  }
  EXPECT_EQ(manager.counters().failures_detected, 0);
}

TEST(TaskManagerTest, ALossyRadiosGapsStretchTheSilenceTimeout) {
  // Reports from UAV 0 arrive every 2 s (most lost): silence_gaps (10) mean gaps, 20 s, is
  // silence; a 12 s gap is not.
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  double t = 0.0;
  const auto others_report = [&](double until_s) {
    for (; t <= until_s + 1e-9; t += 0.2) {
      manager.Receive(Report(1, t, {40, 20}), t);
      manager.Receive(Report(2, t, {70, 30}), t);
      if (std::fmod(t + 1e-9, 2.0) < 0.1) manager.Receive(Report(0, t, {20, 10}), t);
      manager.Update(t);
    }
  };
  others_report(30.0);
  for (double silent_until = t + 12.0; t <= silent_until; t += 0.2) {
    manager.Receive(Report(1, t, {40, 20}), t);
    manager.Receive(Report(2, t, {70, 30}), t);
    manager.Update(t);
  }
  EXPECT_TRUE(manager.alive(0));
  for (double silent_until = t + 10.0; t <= silent_until; t += 0.2)
    manager.Update(t);
  EXPECT_FALSE(manager.alive(0));
  TaskManager::Params strict;
  strict.silence_gaps = 0.0;
  EXPECT_NO_THROW(TaskManager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, strict));
  strict.silence_gaps = -1.0;
  EXPECT_THROW(TaskManager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, strict),
               std::invalid_argument);
}

TEST(TaskManagerTest, AUavReportingItselfUnhealthyFailsAtOnce) {
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  manager.Receive(Report(1, 3.0, {30, 20}));
  manager.Receive(Report(2, 3.0, {70, 30}));
  UavReport report = Report(0, 3.0, {7, 16});
  report.healthy = false;
  manager.Receive(report);
  EXPECT_FALSE(manager.alive(0));
  EXPECT_TRUE(manager.alive(1));
  // Nothing of its strip was swept: the whole strip is handed over, split between the two
  // where it crosses their bisector (x = 53.75 at y = 10): west to UAV 1, east to UAV 2.
  EXPECT_EQ(manager.counters().handovers, 2);
  UavReport done1 = Report(1, 3.2, {30, 20});
  done1.area_done_id = StatusOf(manager.State(3.1), 1).assignment->id;
  manager.Receive(done1);
  const Assignment west = *StatusOf(manager.State(3.3), 1).assignment;
  EXPECT_LT(west.area.Centroid_W().x(), 50.0);
  EXPECT_NEAR(west.area.Centroid_W().y(), 10.0, 0.1);
}

TEST(TaskManagerTest, OlderReportsThanTheLatestAreIgnored) {
  TaskManager manager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, {});
  UavReport newer = Report(0, 10.0, {30, 12});
  newer.claim = ClaimRequest{2, {40, 10, 3}};
  UavReport older = Report(0, 9.8, {29, 12});
  manager.Receive(newer);
  manager.Receive(older);  // would release the claim if it counted
  EXPECT_TRUE(ClaimOf(manager.State(10.1), 0).has_value());
}

TEST(TaskManagerTest, NeedsAUav) {
  EXPECT_THROW(TaskManager(kSearchArea, Eigen::Vector2d::UnitX(), {}, {}), std::invalid_argument);
}

TEST(TaskManagerTest, RejectsParametersOutOfRangeNamingTheField) {
  const auto message = [](auto change) -> std::string {
    TaskManager::Params params;
    change(params);
    try {
      params.Validate();
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "";
  };
  EXPECT_EQ(message([](TaskManager::Params&) {}), "");
  EXPECT_EQ(message([](TaskManager::Params& p) { p.silence_gaps = 0.0; }), "");
  EXPECT_EQ(message([](TaskManager::Params& p) { p.min_help_distance_m = 0.0; }), "");
  using P = TaskManager::Params;
  EXPECT_NE(message([](P& p) { p.silence_timeout_s = 0.0; }).find("silence_timeout_s"),
            std::string::npos);
  EXPECT_NE(message([](P& p) { p.silence_gaps = -1.0; }).find("silence_gaps"), std::string::npos);
  EXPECT_NE(message([](P& p) { p.claim_radius_m = std::nan(""); }).find("claim_radius_m"),
            std::string::npos);
  EXPECT_NE(message([](P& p) { p.coverage_cell_m = 0.0; }).find("coverage_cell_m"),
            std::string::npos);
  EXPECT_NE(message([](P& p) { p.min_handover_area_m2 = -1.0; }).find("min_handover_area_m2"),
            std::string::npos);
  EXPECT_NE(message([](P& p) { p.min_help_distance_m = INFINITY; }).find("min_help_distance_m"),
            std::string::npos);
  P bad;
  bad.popped_radius_m = -2.0;
  EXPECT_THROW(TaskManager(kSearchArea, Eigen::Vector2d::UnitX(), kStarts, bad),
               std::invalid_argument);
}

}  // namespace
}  // namespace talon::control
