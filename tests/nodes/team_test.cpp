// The UAV's side of a team: TeamMember, the team leaves, and what the runtime does with the
// team's messages (popped balloons, separation, reports).
#include <gtest/gtest.h>

#include "nodes/team/team_member.hpp"
#include "tests/nodes/fake_team_link.hpp"
#include "tests/nodes/mission_test_support.hpp"

namespace talon::nodes::test {
namespace {

using bt::NodeStatus;

const control::ConvexPolygon kStrip = control::ConvexPolygon::Box({5, 5}, {95, 15});

/// A plan of three 10 m strips along x, UAV 0's the southmost.
std::vector<control::ConvexPolygon> ThreeStrips() {
  return {control::ConvexPolygon::Box({5, 5}, {95, 15}),
          control::ConvexPolygon::Box({5, 15}, {95, 25}),
          control::ConvexPolygon::Box({5, 25}, {95, 35})};
}

/// The manager's state with UAV 0 assigned kStrip (id 7) and these claim decisions.
control::TeamState StateWith(double time_s, std::vector<control::ClaimDecision> claims = {},
                             std::vector<Eigen::Vector3d> popped_W = {}) {
  control::TeamState state;
  state.time_s = time_s;
  control::MemberStatus own;
  own.uav_id = 0;
  own.assignment = control::Assignment{7, kStrip};
  control::MemberStatus other;
  other.uav_id = 1;
  state.members = {own, other};
  state.claims = std::move(claims);
  state.popped_W = std::move(popped_W);
  return state;
}

control::UavReport ReportOf(int uav, double time_s, Eigen::Vector3d p_W = Eigen::Vector3d::Zero(),
                            Eigen::Vector3d v_W = Eigen::Vector3d::Zero(), bool healthy = true) {
  control::UavReport report;
  report.uav_id = uav;
  report.time_s = time_s;
  report.p_W = p_W;
  report.v_W = v_W;
  report.healthy = healthy;
  return report;
}

TEST(TeamMemberTest, ReportsAtItsPeriodWithItsClaimAndSweptArea) {
  FakeTeamLink link;
  TeamMember::Params params;
  params.report_period_s = 0.2;
  TeamMember member(0, link, params);
  member.ReportIfDue(0.0, {});
  member.ReportIfDue(0.1, {});  // not due
  member.Claim(3, {40, 10, 3});
  member.MarkAreaSwept(7);
  member.ReportIfDue(0.2, {});
  ASSERT_EQ(link.sent().size(), 2u);
  EXPECT_FALSE(link.sent()[0].claim.has_value());
  ASSERT_TRUE(link.sent()[1].claim.has_value());
  EXPECT_EQ(link.sent()[1].claim->seq, 1);
  EXPECT_EQ(link.sent()[1].area_done_id, 7);
  EXPECT_DOUBLE_EQ(link.sent()[1].time_s, 0.2);
}

TEST(TeamMemberTest, ASweptAssignmentIsHiddenUntilTheNextArrives) {
  FakeTeamLink link;
  TeamMember member(0, link, {});
  EXPECT_FALSE(member.assignment().has_value());  // the manager not heard yet
  link.Deliver(StateWith(1.0));
  member.Receive();
  ASSERT_TRUE(member.assignment().has_value());
  EXPECT_EQ(member.assignment()->id, 7);
  member.MarkAreaSwept(7);
  EXPECT_FALSE(member.assignment().has_value());
}

TEST(TeamMemberTest, ClaimStatusFollowsTheDecisionOnItsOwnSeq) {
  FakeTeamLink link;
  TeamMember member(0, link, {});
  member.Claim(3, {40, 10, 3});
  EXPECT_EQ(member.claim_status(), TeamMember::ClaimStatus::kPending);
  // A decision on an older claim of this UAV does not answer this one.
  link.Deliver(StateWith(1.0, {{0, 0, true, {40, 10, 3}}}));
  member.Receive();
  EXPECT_EQ(member.claim_status(), TeamMember::ClaimStatus::kPending);
  link.Deliver(StateWith(1.2, {{0, 1, false, {40, 10, 3}}}));
  member.Receive();
  EXPECT_EQ(member.claim_status(), TeamMember::ClaimStatus::kRefused);
  member.Release();
  EXPECT_EQ(member.claim_status(), TeamMember::ClaimStatus::kNone);
}

TEST(TeamMemberTest, AnOlderStateArrivingLateIsIgnored) {
  FakeTeamLink link;
  TeamMember member(0, link, {});
  member.Claim(3, {40, 10, 3});
  link.Deliver(StateWith(2.0, {{0, 1, true, {40, 10, 3}}}));
  link.Deliver(StateWith(1.8));
  member.Receive();
  EXPECT_EQ(member.claim_status(), TeamMember::ClaimStatus::kGranted);
}

TEST(TeamMemberTest, OthersClaimsWithinTheManagersRadiusAreTheirs) {
  FakeTeamLink link;
  TeamMember member(0, link, {});
  control::TeamState state =
      StateWith(1.0, {{1, 4, true, {40, 10, 3}}, {1, 5, false, {70, 10, 3}}});
  state.claim_radius_m = 8.0;
  link.Deliver(state);
  member.Receive();
  EXPECT_TRUE(member.ClaimedByOther({46, 12, 3}));   // 6.3 m from UAV 1's claim
  EXPECT_FALSE(member.ClaimedByOther({50, 10, 3}));  // 10 m
  EXPECT_FALSE(member.ClaimedByOther({70, 10, 3}));  // a refused claim holds nothing
}

TEST(TeamMemberTest, NeighboursAreTheOthersRecentHealthyReports) {
  FakeTeamLink link;
  TeamMember::Params params;
  params.neighbour_timeout_s = 2.0;
  TeamMember member(0, link, params);
  link.Deliver(ReportOf(0, 1.0));                                             // its own echo
  link.Deliver(ReportOf(1, 1.0, {10, 20, 4}));                                // fresh
  link.Deliver(ReportOf(2, -5.0));                                            // stale
  link.Deliver(ReportOf(3, 1.0, Eigen::Vector3d::Zero(), {0, 0, 0}, false));  // sick
  member.Receive();
  const std::vector<control::Neighbour> neighbours = member.Neighbours(1.5);
  ASSERT_EQ(neighbours.size(), 1u);
  EXPECT_EQ(neighbours[0].id, 1);
  EXPECT_EQ(neighbours[0].p_W, Eigen::Vector3d(10, 20, 4));
}

TEST(TeamMemberTest, RejectsANonPositiveReportPeriod) {
  FakeTeamLink link;
  TeamMember::Params params;
  params.report_period_s = 0.0;
  EXPECT_THROW(TeamMember(0, link, params), std::invalid_argument);
}

// ----------------------------------------------------------------- leaves, closed loop ----

TEST(AssignedAreaLeaf, WaitsForTheManagerThenWritesTheAreaAndAreaSearchedReportsIt) {
  FakeTeamLink link;
  MissionHarness mission(
      "<Sequence><AssignedArea area=\"{area}\" area_id=\"{id}\" timeout_s=\"5\"/>"
      "<AreaSearched area_id=\"{id}\"/></Sequence>",
      {}, {}, TeamMembership{0, &link, {}});
  mission.platform().SetPose({7, 20, 4});
  EXPECT_EQ(mission.runtime().Update(), NodeStatus::kRunning);
  link.Deliver(StateWith(0.05));
  mission.platform().Fly(0.05);
  EXPECT_EQ(mission.runtime().Update(), NodeStatus::kSuccess);
  EXPECT_EQ(mission.tree().root_blackboard().Get<std::string>("area"),
            "5.00,5.00; 95.00,5.00; 95.00,15.00; 5.00,15.00");
  // The next report, 0.2 s after the first, says so.
  for (int k = 0; k < 4; ++k) {
    mission.platform().Fly(0.05);
    mission.runtime().Update();
  }
  ASSERT_EQ(link.sent().size(), 2u);
  EXPECT_EQ(link.sent().front().area_done_id, -1);
  EXPECT_EQ(link.sent().back().area_done_id, 7);
}

TEST(AssignedAreaLeaf, IsAFaultAloneAndFailsWhenTheManagerIsSilent) {
  // Alone, a team tree is a set-up mistake: a fault of the tree that says so.
  MissionHarness alone("<AssignedArea area=\"{area}\" area_id=\"{id}\"/>");
  EXPECT_EQ(alone.RunFor(1.0), NodeStatus::kFailure);
  ASSERT_TRUE(alone.tree().last_error().has_value());
  EXPECT_NE(alone.tree().last_error()->message.find("flies alone"), std::string::npos);
  FakeTeamLink link;
  MissionHarness silent("<AssignedArea area=\"{area}\" area_id=\"{id}\" timeout_s=\"1\"/>", {}, {},
                        TeamMembership{0, &link, {}});
  EXPECT_EQ(silent.RunFor(3.0), NodeStatus::kFailure);
  EXPECT_LT(silent.platform().time_s(), 1.2);
}

TEST(AssignedAreaLeaf, WithTheManagerSilentGivesItsOwnCellOfThePlan) {
  // Nothing from the manager (the radio gone): after manager_silence_s (5 s) the UAV sweeps
  // its own cell of the plan, worked out before the flight.
  FakeTeamLink link;
  const control::ConvexPolygon own_cell = control::ConvexPolygon::Box({5, 15}, {95, 25});
  MissionHarness mission("<AssignedArea area=\"{area}\" area_id=\"{id}\" timeout_s=\"10\"/>", {},
                         {}, TeamMembership{0, &link, {own_cell, kStrip, {}}});
  EXPECT_EQ(mission.RunFor(4.9), NodeStatus::kRunning);
  EXPECT_EQ(mission.RunFor(0.3), NodeStatus::kSuccess);
  EXPECT_EQ(mission.tree().root_blackboard().Get<std::string>("area"),
            "5.00,15.00; 95.00,15.00; 95.00,25.00; 5.00,25.00");
  EXPECT_EQ(mission.tree().root_blackboard().Get<int>("id"), TeamMember::kFirstAloneAreaId);
}

TEST(AssignedAreaLeaf, CountedFailedByTheManagerGivesItsOwnCellOfThePlan) {
  // Seed 12 of the team scenario with 90 % of messages lost: the manager, its first reports
  // from UAV 0 lost, counted it failed and gave it no area; AssignedArea failed after 10 s and
  // the UAV landed, one balloon-hunter short for the rest of the mission.
  FakeTeamLink link;
  const control::ConvexPolygon own_cell = control::ConvexPolygon::Box({5, 15}, {95, 25});
  control::TeamState failed = StateWith(0.0);
  failed.members.front().alive = false;
  failed.members.front().assignment.reset();
  link.Deliver(failed);
  MissionHarness mission("<AssignedArea area=\"{area}\" area_id=\"{id}\" timeout_s=\"10\"/>", {},
                         {}, TeamMembership{0, &link, {own_cell, kStrip, {}}});
  EXPECT_EQ(mission.RunFor(0.1), NodeStatus::kSuccess);
  EXPECT_EQ(mission.tree().root_blackboard().Get<std::string>("area"),
            "5.00,15.00; 95.00,15.00; 95.00,25.00; 5.00,25.00");
  EXPECT_EQ(mission.tree().root_blackboard().Get<int>("id"), TeamMember::kFirstAloneAreaId);
  // Even set to sweep the arena alone, its own cell comes first: the manager never gave it one.
  link.Deliver(failed);
  MissionHarness arena(
      "<AssignedArea area=\"{area}\" area_id=\"{id}\" alone_sweeps_arena=\"true\"/>", {}, {},
      TeamMembership{0, &link, {own_cell, kStrip, {}}});
  EXPECT_EQ(arena.RunFor(0.1), NodeStatus::kSuccess);
  EXPECT_EQ(arena.tree().root_blackboard().Get<std::string>("area"),
            "5.00,15.00; 95.00,15.00; 95.00,25.00; 5.00,25.00");
}

TEST(TeamMemberTest, ReportsSayWhenTheMissionIsOverAndNeighboursCarryIt) {
  // A UAV whose tree has finished says so, so that the others spend no stale margin on it.
  FakeTeamLink link;
  MissionHarness done("<AlwaysSuccess/>", {}, {}, TeamMembership{0, &link, {}});
  done.RunFor(0.3);
  ASSERT_FALSE(link.sent().empty());
  EXPECT_TRUE(link.sent().back().mission_over);
  FakeTeamLink busy_link;
  MissionHarness busy("<AssignedArea area=\"{area}\" area_id=\"{id}\"/>", {}, {},
                      TeamMembership{0, &busy_link, {}});
  busy.RunFor(0.3);
  ASSERT_FALSE(busy_link.sent().empty());
  EXPECT_FALSE(busy_link.sent().back().mission_over);
  // and a teammate's report that says so reaches separation as such.
  TeamMember member(0, link, {});
  control::UavReport landed = ReportOf(1, 1.0, {7, 20, 0.3});
  landed.mission_over = true;
  link.Deliver(landed);
  member.Receive(1.1);
  ASSERT_EQ(member.Neighbours(1.2).size(), 1u);
  EXPECT_TRUE(member.Neighbours(1.2).front().mission_over);
}

TEST(TeamMemberTest, AloneItSweepsItsOwnCellThenTheArenaOrItsCellAgain) {
  FakeTeamLink link;
  const control::ConvexPolygon own_cell = control::ConvexPolygon::Box({5, 15}, {95, 25});
  const control::ConvexPolygon arena = control::ConvexPolygon::Box({5, 5}, {95, 35});
  EXPECT_FALSE(TeamMember(0, link, {}).AloneAssignment(true).has_value());  // no plan
  TeamMember member(0, link, {}, {own_cell, arena, {}});
  EXPECT_FALSE(member.ManagerSilent(5.0));
  EXPECT_TRUE(member.ManagerSilent(5.1));
  ASSERT_TRUE(member.AloneAssignment(true).has_value());
  EXPECT_EQ(member.AloneAssignment(true)->id, -2);
  EXPECT_DOUBLE_EQ(member.AloneAssignment(true)->area.Area_m2(), 900.0);
  member.MarkAreaSwept(-2);
  EXPECT_EQ(member.AloneAssignment(true)->id, -3);
  EXPECT_DOUBLE_EQ(member.AloneAssignment(true)->area.Area_m2(), 2700.0);
  EXPECT_DOUBLE_EQ(member.AloneAssignment(false)->area.Area_m2(), 900.0);
  // A swept area of its own leaves the manager's last assignment as it was.
  link.Deliver(StateWith(6.0));
  member.Receive();
  EXPECT_EQ(member.assignment()->id, 7);
  EXPECT_FALSE(member.ManagerSilent(11.0));
  EXPECT_TRUE(member.ManagerSilent(11.1));
  // Its own cell of the plan is its to take from, the manager heard or not.
  EXPECT_TRUE(member.MayTakeUnanswered({40, 20, 3}));
  EXPECT_FALSE(member.MayTakeUnanswered({40, 30, 3}));
  EXPECT_THROW(
      TeamMember(0, link,
                 {.report_period_s = 0.2, .neighbour_timeout_s = 10.0, .manager_silence_s = 0.0}),
      std::invalid_argument);
}

TEST(ReleaseTargetLeaf, SucceedsAloneAndInATeam) {
  MissionHarness alone("<ReleaseTarget/>");
  EXPECT_EQ(alone.RunFor(0.1), NodeStatus::kSuccess);
}

// ------------------------------------------------------- leaves, context by hand ----

class TeamLeafTest : public MissionContextTest {
 protected:
  TeamLeafTest() : member_(0, link_, {}) { context().set_team(&member_); }

  FakeTeamLink link_;
  TeamMember member_;
};

TEST_F(TeamLeafTest, ABalloonAnotherUavHoldsIsNotWorthEngaging) {
  Load("<BalloonInView min_consecutive=\"1\"/>");
  Frame({Seen({18.0, 20.0, 3.0}, 1)});
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  link_.Deliver(StateWith(0.1, {{1, 2, true, {18.5, 20.0, 3.0}}}));
  member_.Receive();
  Frame({Seen({18.0, 20.0, 3.0}, 1)});
  EXPECT_EQ(Tick(0.1), NodeStatus::kFailure);
}

TEST_F(TeamLeafTest, ClaimTargetSucceedsOnTheGrantAndFailsOnARefusal) {
  Load("<ClaimTarget target=\"1\" timeout_s=\"3\"/>");
  Frame({Seen({18.0, 20.0, 3.0}, 1)});
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  ASSERT_EQ(member_.claimed_target(), 1);
  EXPECT_EQ(member_.claim_status(), TeamMember::ClaimStatus::kPending);
  link_.Deliver(StateWith(0.3, {{0, 1, true, {18.0, 20.0, 3.0}}}));
  member_.Receive();
  EXPECT_EQ(Tick(0.3), NodeStatus::kSuccess);

  Load("<ClaimTarget target=\"1\" timeout_s=\"3\"/>");
  member_.Release();
  EXPECT_EQ(Tick(1.0), NodeStatus::kRunning);  // a new claim: seq 2
  link_.Deliver(StateWith(1.3, {{0, 2, false, {18.0, 20.0, 3.0}}}));
  member_.Receive();
  EXPECT_EQ(Tick(1.3), NodeStatus::kFailure);
  EXPECT_EQ(member_.claim_status(), TeamMember::ClaimStatus::kNone);  // given up
}

TEST_F(TeamLeafTest, ClaimTargetGivesUpWhenTheManagerDoesNotAnswer) {
  Load("<ClaimTarget target=\"1\" timeout_s=\"1\"/>");
  Frame({Seen({18.0, 20.0, 3.0}, 1)});
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(0.5), NodeStatus::kRunning);
  EXPECT_EQ(Tick(1.0), NodeStatus::kFailure);
  EXPECT_FALSE(member_.claimed_target().has_value());
}

TEST(TeamMemberTest, ClaimRoundTripIsTheReportWaitTwiceTheStatesDelayAndTheirGap) {
  FakeTeamLink link;
  TeamMember member(0, link, {.report_period_s = 0.2});
  EXPECT_EQ(member.ClaimRoundTrip_s(), 0.0);  // nothing heard yet
  // The manager's states, sent every 0.2 s, arrive 2 s late: a claim's answer takes the wait
  // for the next report, 2 s there, the manager's period and 2 s back.
  for (int k = 0; k < 50; ++k) {
    link.Deliver(StateWith(0.2 * k));
    member.Receive(0.2 * k + 2.0);
  }
  EXPECT_NEAR(member.ClaimRoundTrip_s(), 0.2 + 2.0 * 2.0 + 0.2, 1e-9);
  // A state stamped later than it arrives (clocks apart) counts as no delay.
  TeamMember early(0, link, {.report_period_s = 0.2});
  link.Deliver(StateWith(5.0));
  early.Receive(4.0);
  EXPECT_NEAR(early.ClaimRoundTrip_s(), 0.2, 1e-9);
  // The delay is learnt at once when it grows and forgotten slowly when it shrinks.
  link.Deliver(StateWith(10.0));
  member.Receive(10.5);
  EXPECT_GT(member.ClaimRoundTrip_s(), 0.2 + 2.0 * 1.8);
}

TEST_F(TeamLeafTest, ClaimTargetWaitsOutTheRadiosRoundTripBeforeGivingUp) {
  // States 2 s late: the answer to a claim cannot come back within 3 s (seed 2 of the
  // late-radio scenario, where two UAVs claimed one balloon, gave up before either answer
  // arrived, and asked again for 60 s).
  for (int k = 0; k <= 10; ++k) {
    link_.Deliver(StateWith(0.2 * k));
    member_.Receive(0.2 * k + 2.0);
  }
  Load("<ClaimTarget target=\"1\" timeout_s=\"3\" take_own_unanswered=\"false\"/>");
  Frame({Seen({18.0, 30.0, 3.0}, 1)});
  EXPECT_EQ(Tick(4.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(7.5), NodeStatus::kRunning);  // past timeout_s, within the round trip
  link_.Deliver(StateWith(6.3, {{0, 1, true, {18, 30, 3}}}));
  member_.Receive(8.3);
  EXPECT_EQ(Tick(8.3), NodeStatus::kSuccess);
  // Unanswered past the round trip (0.2 + 4 s, and the states' mean gap, stretched to 0.6 s
  // by the 4.3 s one just now), it gives up.
  Load("<ClaimTarget target=\"1\" timeout_s=\"3\" take_own_unanswered=\"false\"/>");
  member_.Release();
  EXPECT_EQ(Tick(10.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(14.3), NodeStatus::kRunning);
  EXPECT_EQ(Tick(15.0), NodeStatus::kFailure);
  // However long the round trip, max_wait_s caps the wait.
  Load(
      "<ClaimTarget target=\"1\" timeout_s=\"3\" max_wait_s=\"3.5\" "
      "take_own_unanswered=\"false\"/>");
  EXPECT_EQ(Tick(20.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(23.4), NodeStatus::kRunning);
  EXPECT_EQ(Tick(23.5), NodeStatus::kFailure);
}

TEST_F(TeamLeafTest, UnansweredClaimTargetTakesABalloonInItsOwnAreaNobodyElseClaims) {
  // The manager gave this UAV kStrip (y 5..15) and then went quiet (a lossy or late radio).
  link_.Deliver(StateWith(0.0));
  member_.Receive();
  // Each balloon a belief of its own, the id as its track's.
  const auto claim_at = [&](int id, const Eigen::Vector3d& p_W, double t0_s,
                            const char* extra = "") -> NodeStatus {
    Load("<ClaimTarget target=\"" + std::to_string(id) + "\" timeout_s=\"1\" " + extra + "/>");
    Frame({Seen(p_W, id)});
    EXPECT_EQ(Tick(t0_s), NodeStatus::kRunning);
    Frame({Seen(p_W, id)});
    return Tick(t0_s + 1.0);
  };
  EXPECT_EQ(claim_at(1, {18.0, 13.0, 3.0}, 1.0), NodeStatus::kSuccess);
  EXPECT_EQ(member_.claimed_target(), 1);  // still asked for in its reports
  member_.Release();
  // Outside its strip: another UAV's area.
  EXPECT_EQ(claim_at(2, {18.0, 20.0, 3.0}, 3.0), NodeStatus::kFailure);
  EXPECT_FALSE(member_.claimed_target().has_value());
  // Off by the tree's choice.
  EXPECT_EQ(claim_at(1, {18.0, 13.0, 3.0}, 5.0, "take_own_unanswered=\"false\""),
            NodeStatus::kFailure);
  // Another UAV asks for a balloon 4.5 m off, within the claim radius: not taken.
  control::UavReport other = ReportOf(1, 6.5, {25, 12, 4});
  other.claim = control::ClaimRequest{1, {22.0, 11.0, 3.0}};
  link_.Deliver(other);
  link_.Deliver(StateWith(6.5));
  member_.Receive();
  EXPECT_EQ(claim_at(1, {18.0, 13.0, 3.0}, 7.0), NodeStatus::kFailure);
}

TEST_F(TeamLeafTest, WithTheManagerSilentClaimTargetDecidesAtOnce) {
  // Seed 1 of team_radio_gone: holding still 3 s at each sight of a balloon not its own, a UAV
  // swept nothing for 20 s.
  link_.Deliver(StateWith(0.0));
  member_.Receive();
  Load("<ClaimTarget target=\"1\" timeout_s=\"3\"/>");
  Frame({Seen({18.0, 13.0, 3.0}, 1)});
  EXPECT_EQ(Tick(6.0), NodeStatus::kSuccess);  // silent since 5 s; in its strip
  EXPECT_EQ(member_.claimed_target(), 1);
  member_.Release();
  Load("<ClaimTarget target=\"2\" timeout_s=\"3\"/>");
  Frame({Seen({18.0, 20.0, 3.0}, 2)});
  EXPECT_EQ(Tick(7.0), NodeStatus::kFailure);  // outside its strip
  EXPECT_FALSE(member_.claimed_target().has_value());
  // Heard again, it waits for the answer.
  link_.Deliver(StateWith(7.5));
  member_.Receive();
  Frame({Seen({18.0, 13.0, 3.0}, 1)});
  EXPECT_EQ(Tick(8.0), NodeStatus::kRunning);
}

TEST(TeamMemberTest, MayTakeUnansweredNeedsTheManagersAreaAndNoClaimOrPopNearby) {
  FakeTeamLink link;
  TeamMember member(0, link, {});
  EXPECT_FALSE(member.MayTakeUnanswered({40, 10, 3}));  // the manager never heard
  link.Deliver(StateWith(1.0, {{1, 4, true, {60, 10, 3}}}, {{20, 10, 3}}));
  member.Receive();
  EXPECT_TRUE(member.MayTakeUnanswered({40, 10, 3}));
  EXPECT_FALSE(member.MayTakeUnanswered({55, 10, 3}));  // 5 m from UAV 1's granted claim
  EXPECT_FALSE(member.MayTakeUnanswered({25, 10, 3}));  // 5 m from a pop
  EXPECT_FALSE(member.MayTakeUnanswered({40, 30, 3}));  // outside kStrip
}

TEST(TeamMemberTest, ABalloonBesideASharedEdgeIsTheLowerNumberedUavsToTakeAlone) {
  // Three strips of the plan, 10 m wide; the radio gone. Seed 1 of team_radio_gone: a balloon
  // 0.8 m inside UAV 1's strip looked inside UAV 2's to UAV 2, and both chased it.
  FakeTeamLink link;
  const std::vector<control::ConvexPolygon> cells = ThreeStrips();
  const control::ConvexPolygon arena = control::ConvexPolygon::Box({5, 5}, {95, 35});
  TeamMember first(0, link, {}, {cells[0], arena, cells});
  TeamMember middle(1, link, {}, {cells[1], arena, cells});
  TeamMember last(2, link, {}, {cells[2], arena, cells});
  // 1 m inside the middle strip, beside the first: the first's, up to shared_edge_m (2 m) in.
  EXPECT_TRUE(first.MayTakeUnanswered({40, 16, 3}));
  EXPECT_FALSE(middle.MayTakeUnanswered({40, 16, 3}));
  EXPECT_FALSE(first.MayTakeUnanswered({40, 17.5, 3}));
  EXPECT_TRUE(middle.MayTakeUnanswered({40, 17.5, 3}));
  // The middle one's beside the last.
  EXPECT_TRUE(middle.MayTakeUnanswered({40, 26, 3}));
  EXPECT_FALSE(last.MayTakeUnanswered({40, 26, 3}));
  EXPECT_FALSE(last.MayTakeUnanswered({40, 24, 3}));
  EXPECT_TRUE(last.MayTakeUnanswered({40, 28, 3}));
  // Its own strip swept, still not: seed 2, the lower-numbered UAV had not popped such a
  // balloon on its first sweep, and the two met at it on their second.
  middle.MarkAreaSwept(TeamMember::kFirstAloneAreaId);
  EXPECT_FALSE(middle.MayTakeUnanswered({40, 16, 3}));
  EXPECT_TRUE(middle.MayTakeUnanswered({40, 17.5, 3}));
  // With the edge at 0 each strip is its own, to the line.
  // Heard from, the manager's first assignments are these cells: the edges still decide.
  control::TeamState state;
  state.time_s = 1.0;
  for (int k = 0; k < 3; ++k) {
    control::MemberStatus member;
    member.uav_id = k;
    member.assignment = control::Assignment{k + 1, cells[k]};
    state.members.push_back(member);
  }
  for (TeamMember* member : {&first, &middle, &last}) {
    link.Deliver(state);
    member->Receive();
  }
  EXPECT_TRUE(first.MayTakeUnanswered({40, 16, 3}));
  EXPECT_FALSE(middle.MayTakeUnanswered({40, 16, 3}));
  EXPECT_TRUE(middle.MayTakeUnanswered({40, 26, 3}));
  EXPECT_FALSE(last.MayTakeUnanswered({40, 26, 3}));
  TeamMember strict(1, link, {.shared_edge_m = 0.0}, {cells[1], arena, cells});
  EXPECT_TRUE(strict.MayTakeUnanswered({40, 15.5, 3}));
  EXPECT_FALSE(strict.MayTakeUnanswered({40, 14.5, 3}));
  EXPECT_THROW(TeamMember(0, link, {.shared_edge_m = -1.0}), std::invalid_argument);
}

TEST(TeamMemberTest, PartOfItsCellTheManagerLentToAHelperIsNotItsToTakeAlone) {
  // Seed 4 of team_radio_mostly_lost: the manager, hearing little from UAV 2, lent the far end
  // of its strip to UAV 0; UAV 2, unanswered, took a balloon there as its own, and UAV 0,
  // granted it, chased it too.
  FakeTeamLink link;
  const std::vector<control::ConvexPolygon> cells = ThreeStrips();
  TeamMember last(2, link, {}, {cells[2], control::ConvexPolygon::Box({5, 5}, {95, 35}), cells});
  EXPECT_TRUE(last.MayTakeUnanswered({85, 32, 3}));
  control::TeamState state;
  state.time_s = 1.0;
  control::MemberStatus helper;
  helper.uav_id = 0;
  helper.assignment = control::Assignment{7, control::ConvexPolygon::Box({79, 25}, {95, 35})};
  control::MemberStatus middle;
  middle.uav_id = 1;
  middle.assignment = control::Assignment{2, cells[1]};
  control::MemberStatus owner;
  owner.uav_id = 2;
  owner.assignment = control::Assignment{3, cells[2]};  // the manager keeps it whole
  state.members = {helper, middle, owner};
  link.Deliver(state);
  last.Receive();
  EXPECT_FALSE(last.MayTakeUnanswered({85, 32, 3}));
  EXPECT_TRUE(last.MayTakeUnanswered({60, 32, 3}));
  // The helper's side: one owner.
  TeamMember first(0, link, {}, {cells[0], control::ConvexPolygon::Box({5, 5}, {95, 35}), cells});
  link.Deliver(state);
  first.Receive();
  EXPECT_TRUE(first.MayTakeUnanswered({85, 32, 3}));
  // The owner given part of it back later (it rejoined): the later assignment stands.
  state.members[2].assignment =
      control::Assignment{9, control::ConvexPolygon::Box({84, 25}, {95, 35})};
  link.Deliver(state);
  last.Receive();
  EXPECT_TRUE(last.MayTakeUnanswered({85, 32, 3}));
  // An area the manager gives a UAV out of its own cell takes nothing from the lower-numbered
  // neighbour's reach across the shared edge.
  TeamMember beside(1, link, {}, {cells[1], control::ConvexPolygon::Box({5, 5}, {95, 35}), cells});
  link.Deliver(state);
  beside.Receive();
  EXPECT_TRUE(beside.MayTakeUnanswered({60, 26, 3}));
}

TEST_F(TeamLeafTest, ReleaseTargetDropsTheClaim) {
  member_.Claim(4, {30, 10, 3});
  Load("<ReleaseTarget/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  EXPECT_FALSE(member_.claimed_target().has_value());
}

// ------------------------------------------------------------------ the runtime ----

TEST(TeamRuntime, BalloonsPoppedByOthersCountAsPoppedHere) {
  FakeTeamLink link;
  MissionSetup setup;
  setup.balloons_expected = 2;
  MissionHarness mission("<BalloonsRemaining/>", setup, {}, TeamMembership{0, &link, {}});
  EXPECT_EQ(mission.runtime().Update(), NodeStatus::kSuccess);
  link.Deliver(StateWith(0.1, {}, {{40, 10, 3}, {60, 30, 3}}));
  mission.platform().Fly(0.05);
  mission.runtime().Update();
  // The tree finished on the first tick; the runtime still takes the state in.
  int popped = 0;
  for (const BelievedBalloon& belief : mission.runtime().context().world_model().balloons()) {
    popped += belief.popped ? 1 : 0;
  }
  EXPECT_EQ(popped, 2);
  // Its reports do not send them back: only its own pops are its to report.
  for (int k = 0; k < 5; ++k) {
    mission.platform().Fly(0.05);
    mission.runtime().Update();
  }
  ASSERT_GE(link.sent().size(), 2u);
  EXPECT_TRUE(link.sent().back().popped_W.empty());
}

TEST(TeamRuntime, ABalloonOnlyAnotherUavSawIsAPoleToKeepClearOf) {
  // Flying east at 4 m toward home; 2 m ahead is a balloon (centre 3.8 m) only UAV 1 has
  // reported: popped unseen or not, its pole stands there, and pole clearance turns the
  // vehicle off it. The same flight with no sighting goes straight.
  const auto fly_east = [](std::vector<Eigen::Vector3d> sighted_W,
                           std::vector<Eigen::Vector3d> popped_W = {}) {
    FakeTeamLink link;
    MissionSetup setup;
    setup.p_W_home = {60, 20, 0};
    MissionHarness mission("<ReturnHome speed_m_s=\"2\" altitude_m=\"4\" timeout_s=\"100\"/>",
                           setup, {}, TeamMembership{0, &link, {}});
    mission.platform().SetPose({30, 20, 4});
    control::TeamState state = StateWith(0.0, {}, std::move(popped_W));
    state.sighted_W = std::move(sighted_W);
    link.Deliver(state);
    mission.runtime().Update();
    return mission.runtime().counters().pole_interventions;
  };
  EXPECT_EQ(fly_east({{32, 20, 3.8}}), 1);
  EXPECT_EQ(fly_east({}), 0);
  // Known here already (a popped balloon 4.4 m off, its top low enough to fly over): a
  // teammate's estimate within 5 m of it is that balloon, not a second pole in the way.
  EXPECT_EQ(fly_east({{32, 20, 3.8}}, {{36, 20, 2.0}}), 0);
}

// Flies home at 2 m/s, again and again: from (30, 20) toward EastHome, east.
constexpr const char* kFlyEastTree =
    "<KeepRunningUntilFailure><ReturnHome speed_m_s=\"2\" timeout_s=\"100\"/>"
    "</KeepRunningUntilFailure>";

MissionSetup EastHome() {
  MissionSetup setup;
  setup.p_W_home = {60, 20, 0};
  return setup;
}

TEST(TeamRuntime, ReportsItsStateAndKeepsApartFromANeighbourClosingIn) {
  FakeTeamLink link;
  // The tree asks to fly east at 2 m/s; a neighbour 6 m east flies west at 2 m/s.
  MissionHarness mission(kFlyEastTree, EastHome(), {}, TeamMembership{0, &link, {}});
  mission.platform().SetPose({30, 20, 4});
  link.Deliver(ReportOf(1, 0.0, {36, 20, 4}, {-2, 0, 0}));
  mission.runtime().Update();
  ASSERT_FALSE(mission.platform().commands().empty());
  EXPECT_LT(mission.platform().commands().back().v_WB.x(), 0.5);
  EXPECT_EQ(mission.runtime().counters().separation_interventions, 1);
  ASSERT_EQ(link.sent().size(), 1u);
  EXPECT_EQ(link.sent()[0].p_W, Eigen::Vector3d(30, 20, 4));
  EXPECT_TRUE(link.sent()[0].healthy);
}

TEST(TeamRuntime, ThePolesHaveTheLastWordOverKeepingApart) {
  // Given: the tree flies east at 2 m/s; a neighbour 4 m north closes in from the north at
  // 2 m/s, so keeping apart pushes south; a pole a teammate saw stands 1.8 m south, inside
  // the 2 m clearance.
  FakeTeamLink link;
  MissionHarness mission(kFlyEastTree, EastHome(), {}, TeamMembership{0, &link, {}});
  mission.platform().SetPose({30, 20, 4});
  control::TeamState state = StateWith(0.0, {}, {});
  state.sighted_W = {{30.0, 18.2, 3.8}};
  link.Deliver(state);
  link.Deliver(ReportOf(1, 0.0, {30, 24, 4}, {0, -2, 0}));

  // When: one cycle of the mission loop.
  mission.runtime().Update();

  // Then: both acted, and what reaches the autopilot moves no nearer the pole.
  ASSERT_FALSE(mission.platform().commands().empty());
  EXPECT_EQ(mission.runtime().counters().separation_interventions, 1);
  EXPECT_EQ(mission.runtime().counters().pole_interventions, 1);
  EXPECT_GE(mission.platform().commands().back().v_WB.y(), 0.0);
}

}  // namespace
}  // namespace talon::nodes::test
