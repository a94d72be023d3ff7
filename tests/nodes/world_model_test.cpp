#include "nodes/world_model/world_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace talon::nodes {
namespace {

/// A confirmed estimate of a balloon at p_WT from track_id, at range_m, with one sigma of
/// sigma_m (the larger of along and across the ray; no bearing error here).
perception::BalloonEstimate At(const Eigen::Vector3d& p_WT, std::int64_t track_id,
                               double range_m = 5.0, double sigma_m = 0.5, bool confirmed = true) {
  perception::BalloonEstimate estimate;
  estimate.track_id = track_id;
  estimate.confirmed = confirmed;
  estimate.p_WT = p_WT;
  estimate.range_m = range_m;
  estimate.range_sigma_m = sigma_m;
  estimate.bearing_sigma_rad = 0.0;
  estimate.box_px = cv::Rect2d(300.0, 200.0, 20.0, 30.0);
  return estimate;
}

const Eigen::Vector3d kA(20.0, 10.0, 2.5);

TEST(WorldModel, ConfirmedEstimateMakesABelief) {
  WorldModel model;
  model.Update({At(kA, 7, 6.0)}, 1.0);
  ASSERT_EQ(model.balloons().size(), 1u);
  const BelievedBalloon& belief = model.balloons().front();
  EXPECT_EQ(belief.id, 1);
  EXPECT_EQ(belief.p_W, kA);
  EXPECT_DOUBLE_EQ(belief.sigma_m, 0.5);
  EXPECT_EQ(belief.track_id, 7);
  EXPECT_TRUE(belief.in_view);
  EXPECT_EQ(belief.sightings, 1);
  EXPECT_EQ(belief.consecutive_frames, 1);
  EXPECT_DOUBLE_EQ(belief.first_seen_s, 1.0);
  EXPECT_DOUBLE_EQ(belief.last_seen_s, 1.0);
  EXPECT_DOUBLE_EQ(belief.range_m, 6.0);
  // The box (300, 200, 20, 30) has its centre at (310, 215).
  EXPECT_EQ(belief.pixel_px, Eigen::Vector2d(310.0, 215.0));
  EXPECT_DOUBLE_EQ(belief.box_width_px, 20.0);
  EXPECT_EQ(model.RemainingCount(), 1);
}

TEST(WorldModel, BeliefSigmaHasTheSwayFloor) {
  // An estimate better than the 0.15 m floor still makes a belief of 0.15 m.
  WorldModel model;
  model.Update({At(kA, 7, 5.0, 0.02)}, 0.0);
  ASSERT_EQ(model.balloons().size(), 1u);
  EXPECT_DOUBLE_EQ(model.balloons().front().sigma_m, 0.15);
}

TEST(WorldModel, SameTrackFusesByInverseVariance) {
  // Given a belief of sigma 0.5 at A, when the same track reports B with sigma 0.5, then the
  // belief moves to the midpoint and its sigma falls to 0.5 / sqrt(2).
  WorldModel model;
  const Eigen::Vector3d kB = kA + Eigen::Vector3d(0.4, -0.2, 0.1);
  model.Update({At(kA, 7)}, 0.0);
  model.Update({At(kB, 7)}, 0.1);
  ASSERT_EQ(model.balloons().size(), 1u);
  const BelievedBalloon& belief = model.balloons().front();
  EXPECT_LT((belief.p_W - 0.5 * (kA + kB)).norm(), 1e-12);
  EXPECT_NEAR(belief.sigma_m, 0.5 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(belief.sightings, 2);
  EXPECT_DOUBLE_EQ(belief.first_seen_s, 0.0);
  EXPECT_DOUBLE_EQ(belief.last_seen_s, 0.1);
}

TEST(WorldModel, UnequalSigmasWeighByInverseVariance) {
  // Belief sigma 0.5 (variance 0.25), estimate sigma 1.0 (variance 1): gain 0.25 / 1.25.
  WorldModel model;
  const Eigen::Vector3d kB = kA + Eigen::Vector3d(1.0, 0.0, 0.0);
  model.Update({At(kA, 7, 5.0, 0.5)}, 0.0);
  model.Update({At(kB, 7, 5.0, 1.0)}, 0.1);
  ASSERT_EQ(model.balloons().size(), 1u);
  EXPECT_NEAR(model.balloons().front().p_W.x(), kA.x() + 0.2, 1e-12);
  EXPECT_NEAR(model.balloons().front().sigma_m, std::sqrt(0.25 * 0.8), 1e-12);
}

TEST(WorldModel, UnconfirmedEstimateAloneMakesNothing) {
  WorldModel model;
  model.Update({At(kA, 7, 5.0, 0.5, /*confirmed=*/false)}, 0.0);
  EXPECT_TRUE(model.balloons().empty());
}

TEST(WorldModel, UnconfirmedEstimateRefreshesItsOwnTrack) {
  WorldModel model;
  model.Update({At(kA, 7)}, 0.0);
  model.Update({At(kA, 7, 4.0, 0.5, /*confirmed=*/false)}, 0.1);
  ASSERT_EQ(model.balloons().size(), 1u);
  EXPECT_TRUE(model.balloons().front().in_view);
  EXPECT_DOUBLE_EQ(model.balloons().front().range_m, 4.0);
  EXPECT_EQ(model.balloons().front().consecutive_frames, 2);
}

TEST(WorldModel, FarEstimateIsIgnored) {
  // max_range_m is 14 m by default: 14.5 m is ignored, 13.5 m is not.
  WorldModel model;
  model.Update({At(kA, 7, 14.5)}, 0.0);
  EXPECT_TRUE(model.balloons().empty());
  model.Update({At(kA, 7, 13.5)}, 0.1);
  EXPECT_EQ(model.balloons().size(), 1u);
}

TEST(WorldModel, TrackThatJumpsInTheWorldIsReleasedAndMakesANewBelief) {
  // Track 7 at A, then at A + 5 m: beyond gate_m + 3 sigma = 1.5 + 1.5 m. The first belief
  // lets the track go and stays where it was; a second belief takes the track.
  WorldModel model;
  const Eigen::Vector3d kFar = kA + Eigen::Vector3d(5.0, 0.0, 0.0);
  model.Update({At(kA, 7)}, 0.0);
  model.Update({At(kFar, 7)}, 0.1);
  ASSERT_EQ(model.balloons().size(), 2u);
  const BelievedBalloon* first = model.Find(1);
  const BelievedBalloon* second = model.Find(2);
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(first->p_W, kA);
  EXPECT_EQ(first->track_id, -1);
  EXPECT_FALSE(first->in_view);
  EXPECT_EQ(second->p_W, kFar);
  EXPECT_EQ(second->track_id, 7);
  EXPECT_TRUE(second->in_view);
}

TEST(WorldModel, TrackThatMovesWithinTheGateStaysFused) {
  // The counterpart: 2.5 m is inside gate_m + 3 sigma = 3 m, so the belief keeps the track.
  WorldModel model;
  model.Update({At(kA, 7)}, 0.0);
  model.Update({At(kA + Eigen::Vector3d(2.5, 0.0, 0.0), 7)}, 0.1);
  ASSERT_EQ(model.balloons().size(), 1u);
  EXPECT_EQ(model.balloons().front().track_id, 7);
}

TEST(WorldModel, TwoBeliefsWithinMergeDistanceMergeKeepingTheOlderId) {
  // Given belief 1 from track 1 at A, when track 1 sees A again and a second track sees a
  // balloon 1 m away (under merge_distance_m = 1.2) in the same frame, then the second belief
  // is merged into belief 1, weighted by sightings: (2 A + 1 B) / 3.
  WorldModel model;
  const Eigen::Vector3d kB = kA + Eigen::Vector3d(0.0, 1.0, 0.0);
  model.Update({At(kA, 1)}, 0.0);
  model.Update({At(kA, 1), At(kB, 2)}, 0.1);
  ASSERT_EQ(model.balloons().size(), 1u);
  const BelievedBalloon& kept = model.balloons().front();
  EXPECT_EQ(kept.id, 1);
  EXPECT_DOUBLE_EQ(kept.first_seen_s, 0.0);
  EXPECT_EQ(kept.sightings, 3);
  EXPECT_LT((kept.p_W - (2.0 * kA + kB) / 3.0).norm(), 1e-12);
  // The merged id still finds the belief that absorbed it, so a tree's target survives.
  ASSERT_NE(model.Find(2), nullptr);
  EXPECT_EQ(model.Find(2)->id, 1);
  // A later balloon gets a fresh id: ids are never reused.
  model.Update({At(kA + Eigen::Vector3d(8.0, 0.0, 0.0), 3)}, 0.2);
  EXPECT_NE(model.Find(3), nullptr);
}

TEST(WorldModel, TwoBeliefsBeyondMergeDistanceStayApart) {
  WorldModel model;
  const double apart_m = WorldModel::Params{}.merge_distance_m + 0.3;
  model.Update({At(kA, 1), At(kA + Eigen::Vector3d(0.0, apart_m, 0.0), 2)}, 0.0);
  EXPECT_EQ(model.balloons().size(), 2u);
}

TEST(WorldModel, SightingNearAPoppedBeliefMakesNoNewOne) {
  // Merging is shrunk to 0.3 m so only the popped gate (1 m) decides.
  WorldModel::Params params;
  params.merge_distance_m = 0.3;
  WorldModel model(params);
  model.Update({At(kA, 1)}, 0.0);
  model.Find(1)->popped = true;
  model.Update({At(kA + Eigen::Vector3d(0.8, 0.0, 0.0), 5)}, 0.1);
  EXPECT_EQ(model.balloons().size(), 1u);
  EXPECT_FALSE(model.Find(1)->in_view);
  EXPECT_EQ(model.RemainingCount(), 0);
  // Beyond the popped gate a sighting is a new balloon.
  model.Update({At(kA + Eigen::Vector3d(2.0, 0.0, 0.0), 6)}, 0.2);
  EXPECT_EQ(model.balloons().size(), 2u);
  EXPECT_EQ(model.RemainingCount(), 1);
}

TEST(WorldModel, TwoPoppedBeliefsOfOneBalloonCountOnce) {
  // Seed 12092: a track slid 1.6 m off its balloon as the vehicle passed; the look back at
  // that spot found nothing, so it was believed popped, and a fresh belief of the balloon
  // itself was popped next. Five beliefs popped, four balloons: the mission went home.
  WorldModel model;
  model.Update({At(kA, 1), At(kA + Eigen::Vector3d(0.0, 1.6, 0.0), 2)}, 0.0);
  ASSERT_EQ(model.balloons().size(), 2u);
  model.Find(1)->popped = true;
  EXPECT_EQ(model.PoppedCount(), 1);
  model.Find(2)->popped = true;
  EXPECT_EQ(model.PoppedCount(), 1);
}

TEST(WorldModel, APoppedBeliefWhoseTrackSlidAwayStillCountsAsItsBalloon) {
  // Seed 473 of mbzirc2020.xml, a 5.5 m/s wind: the target's track slid 2 m off its swaying
  // balloon during the approach, dragging the belief with it; a fresh belief took the
  // balloon. The look back at the slid belief's spot found nothing (popped), the fresh one
  // was attacked and popped: 2.4 m apart, the two counted as two balloons, five believed
  // popped of four, and the mission went home. Where the slid belief had been counts.
  WorldModel model;
  constexpr double kCloseIn_m = 2.0;
  model.Update({At(kA, 1, kCloseIn_m)}, 0.0);
  const Eigen::Vector3d slide_W(-1.2, 2.4, 0.0);
  for (int step = 1; step <= 80; ++step) {
    model.Update({At(kA + slide_W * std::min(1.0, step / 20.0), 1, kCloseIn_m)}, 0.1 * step);
  }
  model.Update({At(kA, 2, kCloseIn_m)}, 8.1);
  ASSERT_EQ(model.balloons().size(), 2u);
  const double apart_m = (model.Find(1)->p_W - model.Find(2)->p_W).head<2>().norm();
  ASSERT_GT(apart_m, WorldModel::Params{}.same_popped_balloon_m);
  EXPECT_GT(model.Find(1)->places_W.size(), 2u);
  for (const int id : {1, 2})
    model.Find(id)->popped = true;
  EXPECT_EQ(model.PoppedCount(), 1) << apart_m << " m apart";
}

TEST(WorldModel, ABeliefKeepsAPlaceEachStepItMovesUpToMaxPlaces) {
  WorldModel::Params params;
  params.place_step_m = 0.5;
  params.max_places = 3;
  WorldModel model(params);
  model.Update({At(kA, 1, 2.0)}, 0.0);
  ASSERT_EQ(model.Find(1)->places_W.size(), 1u);
  EXPECT_EQ(model.Find(1)->places_W.front(), kA.head<2>());
  // A sighting that moves the belief less than place_step_m keeps no place.
  model.Find(1)->p_W.x() += 0.3;
  model.Update({At(model.Find(1)->p_W, 1, 2.0)}, 0.1);
  EXPECT_EQ(model.Find(1)->places_W.size(), 1u);
  for (int step = 1; step <= 4; ++step) {
    model.Find(1)->p_W.x() += 0.6;
    model.Update({At(model.Find(1)->p_W, 1, 2.0)}, 0.1 + 0.1 * step);
  }
  EXPECT_EQ(model.Find(1)->places_W.size(), 3u);
  EXPECT_NEAR(model.Find(1)->places_W[1].x(), kA.x() + 0.9, 1e-9);
}

TEST(WorldModel, APlaceIsKeptOnlyFromASightingWithinPlaceWithin) {
  WorldModel model;
  model.Update({At(kA, 1, 9.0)}, 0.0);
  EXPECT_TRUE(model.Find(1)->places_W.empty());
  model.Update({At(kA, 1, WorldModel::Params{}.place_within_m)}, 0.1);
  EXPECT_EQ(model.Find(1)->places_W.size(), 1u);
}

TEST(WorldModel, PlaceParametersOutOfRangeAreRejected) {
  WorldModel::Params params;
  params.place_step_m = 0.0;
  EXPECT_THROW(WorldModel{params}, std::invalid_argument);
  params = {};
  params.max_places = 0;
  EXPECT_THROW(WorldModel{params}, std::invalid_argument);
  params = {};
  params.max_places = 1025;
  EXPECT_THROW(WorldModel{params}, std::invalid_argument);
  params = {};
  params.place_within_m = -1.0;
  EXPECT_THROW(WorldModel{params}, std::invalid_argument);
}

TEST(WorldModel, TwoPoppedBalloonsThreeMetresApartSeenCloseInCountTwice) {
  // close_together's pair, each seen from 2 m and its place kept: three metres apart stays
  // two balloons however long each is watched.
  WorldModel model;
  const Eigen::Vector3d kB = kA + Eigen::Vector3d(3.0, 0.0, 0.0);
  for (int frame = 0; frame < 10; ++frame) {
    model.Update({At(kA, 1, 2.0), At(kB, 2, 2.0)}, 0.1 * frame);
  }
  ASSERT_EQ(model.balloons().size(), 2u);
  ASSERT_FALSE(model.Find(1)->places_W.empty());
  ASSERT_FALSE(model.Find(2)->places_W.empty());
  for (const int id : {1, 2})
    model.Find(id)->popped = true;
  EXPECT_EQ(model.PoppedCount(), 2);
}

TEST(WorldModel, AMergedBeliefKeepsTheAbsorbedOnesPlaces) {
  // Two tracks of one balloon, born apart and fused together: the survivor knows both places.
  WorldModel model;
  model.Update({At(kA, 1, 2.0), At(kA + Eigen::Vector3d(0.0, 2.2, 0.0), 2, 2.0)}, 0.0);
  ASSERT_EQ(model.balloons().size(), 2u);
  for (int frame = 1; frame <= 40; ++frame) {
    model.Update({At(kA, 1, 2.0), At(kA + Eigen::Vector3d(0.0, 0.5, 0.0), 2, 2.0)}, 0.1 * frame);
  }
  ASSERT_EQ(model.balloons().size(), 1u);
  const std::vector<Eigen::Vector2d>& places_W = model.balloons().front().places_W;
  EXPECT_TRUE(std::any_of(places_W.begin(), places_W.end(), [&](const Eigen::Vector2d& p_W) {
    return (p_W - (kA.head<2>() + Eigen::Vector2d(0.0, 2.2))).norm() < 1e-9;
  }));
}

TEST(WorldModel, PoppedBalloonsFurtherApartThanOneBalloonCountEach) {
  // close_together's balloons stand 3 m apart: two pops.
  WorldModel model;
  const double apart_m = WorldModel::Params{}.same_popped_balloon_m + 1.0;
  model.Update({At(kA, 1), At(kA + Eigen::Vector3d(apart_m, 0.0, 0.0), 2)}, 0.0);
  for (const int id : {1, 2})
    model.Find(id)->popped = true;
  EXPECT_EQ(model.PoppedCount(), 2);
}

TEST(WorldModel, NearestInViewPicksTheNearestByRange) {
  WorldModel model;
  model.Update({At(kA, 1, 9.0), At(kA + Eigen::Vector3d(0.0, 5.0, 0.0), 2, 4.0)}, 0.0);
  EXPECT_EQ(model.NearestInView(1, 6), 2);
}

TEST(WorldModel, NearestInViewHonoursMinConsecutive) {
  WorldModel model;
  model.Update({At(kA, 1)}, 0.0);
  EXPECT_EQ(model.NearestInView(2, 6), std::nullopt);
  model.Update({At(kA, 1)}, 0.1);
  EXPECT_EQ(model.NearestInView(2, 6), 1);
}

TEST(WorldModel, NearestInViewHonoursMaxAttempts) {
  WorldModel model;
  model.Update({At(kA, 1)}, 0.0);
  model.Find(1)->attempts = 3;
  EXPECT_EQ(model.NearestInView(1, 3), std::nullopt);
  EXPECT_EQ(model.NearestInView(1, 4), 1);
}

TEST(WorldModel, NearestInViewSkipsPoppedAndTakesTheNextNearest) {
  WorldModel model;
  model.Update({At(kA, 1, 4.0), At(kA + Eigen::Vector3d(0.0, 5.0, 0.0), 2, 9.0)}, 0.0);
  model.Find(1)->popped = true;
  EXPECT_EQ(model.NearestInView(1, 6), 2);
  model.Find(2)->popped = true;
  EXPECT_EQ(model.NearestInView(1, 6), std::nullopt);
}

TEST(WorldModel, ConsecutiveFramesResetOnAFrameThatMisses) {
  WorldModel model;
  model.Update({At(kA, 1)}, 0.0);
  model.Update({At(kA, 1)}, 0.1);
  EXPECT_EQ(model.Find(1)->consecutive_frames, 2);
  model.Update({}, 0.2);
  EXPECT_EQ(model.Find(1)->consecutive_frames, 0);
  EXPECT_FALSE(model.Find(1)->in_view);
  EXPECT_EQ(model.NearestInView(0, 6), std::nullopt);
  model.Update({At(kA, 1)}, 0.3);
  EXPECT_EQ(model.Find(1)->consecutive_frames, 1);
  EXPECT_EQ(model.Find(1)->sightings, 3);
}

TEST(WorldModel, ABalloonPoppedElsewhereMarksTheBeliefNearItOnce) {
  WorldModel model;
  model.Update({At(kA, 1)}, 0.0);
  ASSERT_EQ(model.balloons().size(), 1u);
  // A teammate's estimate 2 m off (within the 2.5 m team gate) is this balloon.
  model.MarkPoppedElsewhere(kA + Eigen::Vector3d(2.0, 0.0, 0.0));
  ASSERT_EQ(model.balloons().size(), 1u);
  EXPECT_TRUE(model.balloons()[0].popped);
  EXPECT_TRUE(model.balloons()[0].popped_elsewhere);
  EXPECT_EQ(model.RemainingCount(), 0);
  model.MarkPoppedElsewhere(kA + Eigen::Vector3d(2.0, 0.0, 0.0));  // told again
  EXPECT_EQ(model.balloons().size(), 1u);
}

TEST(WorldModel, ABalloonPoppedElsewhereNeverSeenHereBecomesAPoppedBelief) {
  WorldModel model;
  model.MarkPoppedElsewhere(kA);
  ASSERT_EQ(model.balloons().size(), 1u);
  EXPECT_TRUE(model.balloons()[0].popped);
  // Its remains seen later join the popped belief instead of becoming a balloon to chase.
  model.Update({At(kA + Eigen::Vector3d(0.3, 0.0, 0.0), 5)}, 1.0);
  EXPECT_EQ(model.balloons().size(), 1u);
  EXPECT_EQ(model.NearestInView(1, 6), std::nullopt);
}

TEST(WorldModel, WhatItTellsTheTeamIsItsOwnPopsAndTheBalloonsStillStanding) {
  WorldModel model;
  const Eigen::Vector3d kB = kA + Eigen::Vector3d(10.0, 0.0, 0.0);
  const Eigen::Vector3d kC = kA + Eigen::Vector3d(0.0, 10.0, 0.0);
  model.Update({At(kA, 1), At(kB, 2)}, 0.0);
  model.Find(1)->popped = true;   // popped here
  model.MarkPoppedElsewhere(kC);  // a teammate's pop, never seen here
  ASSERT_EQ(model.PoppedHere_W().size(), 1u);
  EXPECT_TRUE(model.PoppedHere_W()[0].isApprox(kA, 0.3));
  ASSERT_EQ(model.Standing_W().size(), 1u);
  EXPECT_TRUE(model.Standing_W()[0].isApprox(kB, 0.3));
  EXPECT_TRUE(model.Knows(kC + Eigen::Vector3d(2.0, 0.0, 0.0), 2.5));
  EXPECT_FALSE(model.Knows(kC + Eigen::Vector3d(3.0, 0.0, 0.0), 2.5));
}

TEST(WorldModel, RejectsBadParams) {
  WorldModel::Params params;
  params.gate_m = 0.0;
  EXPECT_THROW(WorldModel{params}, std::invalid_argument);
  params = {};
  params.max_range_m = -1.0;
  EXPECT_THROW(WorldModel{params}, std::invalid_argument);
}

/// An estimate of track_id whose depth reading put it further off than its size does.
perception::BalloonEstimate Refuted(const Eigen::Vector3d& p_WT, std::int64_t track_id) {
  perception::BalloonEstimate estimate = At(p_WT, track_id);
  estimate.depth_refuted = true;
  return estimate;
}

TEST(WorldModel, DepthRefutedEstimatesMakeNoBelief) {
  WorldModel model;
  model.Update({Refuted(kA, 7)}, 0.0);
  EXPECT_TRUE(model.balloons().empty());
}

TEST(WorldModel, ATrackTheDepthCameraRefutesIsClutterFromThenOn) {
  // Given a belief of track 7, seen from beyond the depth camera's reach:
  WorldModel model;
  for (int frame = 0; frame < 3; ++frame)
    model.Update({At(kA, 7)}, 0.1 * frame);
  ASSERT_EQ(model.balloons().size(), 1u);
  ASSERT_TRUE(model.NearestInView(3, 6).has_value());
  // when the depth camera refutes two frames it still stands, out of view for them;
  model.Update({Refuted(kA, 7)}, 0.3);
  model.Update({Refuted(kA, 7)}, 0.4);
  EXPECT_FALSE(model.balloons().front().refuted);
  EXPECT_FALSE(model.balloons().front().in_view);
  // at the third it is refuted: never engaged, not counted as standing;
  model.Update({Refuted(kA, 7)}, 0.5);
  EXPECT_TRUE(model.balloons().front().refuted);
  EXPECT_EQ(model.RemainingCount(), 0);
  EXPECT_TRUE(model.Standing_W().empty());
  // and the same track seen from afar again (nothing refutes it there) brings no new belief.
  for (int frame = 0; frame < 5; ++frame) {
    model.Update({At(kA + Eigen::Vector3d(3.0, 0.0, 0.0), 7)}, 0.6 + 0.1 * frame);
  }
  ASSERT_EQ(model.balloons().size(), 1u);
  EXPECT_FALSE(model.NearestInView(1, 6).has_value());
}

TEST(WorldModel, AgreeingDepthClearsARefutation) {
  // A balloon refuted by a few misregistered depth images is one again once depth agrees.
  WorldModel model;
  model.Update({At(kA, 7)}, 0.0);
  for (int frame = 1; frame <= 3; ++frame)
    model.Update({Refuted(kA, 7)}, 0.1 * frame);
  ASSERT_TRUE(model.balloons().front().refuted);
  perception::BalloonEstimate agreeing = At(kA, 7);
  agreeing.depth_fused = true;
  for (int frame = 4; frame <= 8; ++frame)
    model.Update({agreeing}, 0.1 * frame);
  EXPECT_FALSE(model.balloons().front().refuted);
  EXPECT_TRUE(model.balloons().front().in_view);
  EXPECT_EQ(model.RemainingCount(), 1);
}

TEST(WorldModel, RefutationsOfOneTrackLeaveOtherBeliefsAlone) {
  // Clutter seen past a balloon: its refuted sightings near the balloon's belief do not count
  // against that belief, which holds another track.
  WorldModel model;
  model.Update({At(kA, 7)}, 0.0);
  for (int frame = 1; frame <= 4; ++frame) {
    model.Update({At(kA, 7), Refuted(kA + Eigen::Vector3d(0.3, 0.0, 0.0), 8)}, 0.1 * frame);
  }
  ASSERT_EQ(model.balloons().size(), 1u);
  EXPECT_FALSE(model.balloons().front().refuted);
  EXPECT_TRUE(model.balloons().front().in_view);
}

/// A camera flying across the line of sight at 2 m/s, 30 frames a second, looking at
/// something at p_W_object whose size says it is size_fraction of its true distance away:
/// the confirmed estimate of one frame (track 9) as the localiser gives it.
perception::BalloonEstimate SweepSighting(int frame, const Eigen::Vector3d& p_W_object,
                                          double size_fraction) {
  const Eigen::Vector3d p_WC(0.0, -3.0 + frame * (2.0 / 30.0), 4.0);
  const Eigen::Vector3d to_object_W = p_W_object - p_WC;
  const double vision_range_m = size_fraction * to_object_W.norm();
  perception::BalloonEstimate estimate =
      At(p_WC + to_object_W.normalized() * vision_range_m, 9, vision_range_m, 0.5);
  estimate.p_WC = p_WC;
  estimate.vision_range_m = vision_range_m;
  return estimate;
}

TEST(WorldModel, ATrackThatTriangulatesFarBeyondItsSizeIsClutter) {
  // Green clutter 22 m off whose outline passes for a balloon at 11 m (half its distance),
  // beyond the depth camera's reach. Swept past, its rays span 4 degrees after about 1.6 m
  // (22 m x 4 degrees, 24 frames); a few frames on it is refuted, never engaged.
  const Eigen::Vector3d p_W_clutter(22.0, 0.0, 0.5);
  WorldModel model;
  int frame = 0;
  for (; frame < 20; ++frame)
    model.Update({SweepSighting(frame, p_W_clutter, 0.5)}, frame / 30.0);
  ASSERT_FALSE(model.balloons().empty());
  EXPECT_FALSE(model.balloons().front().refuted) << "refuted before the span allowed it";
  for (; frame < 40; ++frame)
    model.Update({SweepSighting(frame, p_W_clutter, 0.5)}, frame / 30.0);
  const auto holding = std::find_if(model.balloons().begin(), model.balloons().end(),
                                    [](const BelievedBalloon& b) { return b.track_id == 9; });
  ASSERT_NE(holding, model.balloons().end());
  EXPECT_TRUE(holding->refuted);
  EXPECT_FALSE(model.NearestInView(1, 6).has_value());
}

TEST(WorldModel, RefutedClutterSeenAgainFromElsewhereMakesNoBelief) {
  // Clutter refuted by parallax is kept where it triangulated; seen later by a new track from
  // another place, its ghost lands somewhere new (half way along the new ray) and gives no
  // belief, while a balloon seen at the same time off that ray does.
  const Eigen::Vector3d p_W_clutter(22.0, 0.0, 0.5);
  WorldModel model;
  for (int frame = 0; frame < 40; ++frame) {
    model.Update({SweepSighting(frame, p_W_clutter, 0.5)}, frame / 30.0);
  }
  ASSERT_EQ(model.clutter_W().size(), 1u);
  EXPECT_NEAR((model.clutter_W().front() - p_W_clutter).norm(), 0.0, 1e-6);

  const Eigen::Vector3d p_WC(6.0, 12.0, 4.0);
  const Eigen::Vector3d to_clutter_W = p_W_clutter - p_WC;
  perception::BalloonEstimate ghost =
      At(p_WC + 0.5 * to_clutter_W, 10, 0.5 * to_clutter_W.norm(), 0.5);
  ghost.p_WC = p_WC;
  ghost.vision_range_m = ghost.range_m;
  const Eigen::Vector3d p_W_balloon(12.0, 6.0, 3.0);
  perception::BalloonEstimate balloon = At(p_W_balloon, 11, (p_W_balloon - p_WC).norm(), 0.5);
  balloon.p_WC = p_WC;
  balloon.vision_range_m = balloon.range_m;
  for (int frame = 0; frame < 10; ++frame)
    model.Update({ghost, balloon}, 2.0 + frame / 30.0);
  const std::optional<int> nearest = model.NearestInView(3, 6);
  ASSERT_TRUE(nearest.has_value());
  EXPECT_NEAR((model.Find(*nearest)->p_W - p_W_balloon).norm(), 0.0, 1e-6);
  for (const BelievedBalloon& belief : model.balloons()) {
    EXPECT_NE(belief.track_id, 10) << "the ghost made belief " << belief.id;
  }
}

TEST(WorldModel, ADepthRefutedTrackIsKeptAsClutterWhereTheDepthCameraSawIt) {
  WorldModel model;
  perception::BalloonEstimate refuted = At(Eigen::Vector3d(5.0, 0.0, 4.0), 12, 5.0, 0.5);
  refuted.p_WC = Eigen::Vector3d(0.0, 0.0, 4.0);
  refuted.depth_refuted = true;
  refuted.depth_refuting_range_m = 9.0;
  for (int frame = 0; frame < 3; ++frame)
    model.Update({refuted}, frame / 30.0);
  ASSERT_EQ(model.clutter_W().size(), 1u);
  EXPECT_NEAR((model.clutter_W().front() - Eigen::Vector3d(9.0, 0.0, 4.0)).norm(), 0.0, 1e-9);
  // Nothing within the depth camera's span: where it is is not known, so nothing is kept.
  refuted.track_id = 13;
  refuted.p_WT = Eigen::Vector3d(0.0, 5.0, 4.0);
  refuted.depth_refuting_range_m = std::numeric_limits<double>::infinity();
  for (int frame = 3; frame < 6; ++frame)
    model.Update({refuted}, frame / 30.0);
  EXPECT_EQ(model.clutter_W().size(), 1u);
}

TEST(WorldModel, ABalloonWhereItsSizeSaysIsNotRefutedByParallax) {
  // The same sweep past a balloon 11 m off whose size says 11 m, and past one that sways:
  // its estimates wander 0.2 m across the line of sight as the UAV passes.
  WorldModel model;
  const Eigen::Vector3d p_W_balloon(11.0, 0.0, 3.0);
  for (int frame = 0; frame < 90; ++frame) {
    const Eigen::Vector3d sway_W(0.0, 0.2 * std::sin(frame / 15.0), 0.0);
    model.Update({SweepSighting(frame, p_W_balloon + sway_W, 1.0)}, frame / 30.0);
  }
  ASSERT_EQ(model.balloons().size(), 1u);
  EXPECT_FALSE(model.balloons().front().refuted);
  EXPECT_TRUE(model.balloons().front().verified);
  EXPECT_TRUE(model.NearestInView(1, 6).has_value());
}

TEST(WorldModel, ABeliefIsVerifiedByAgreeingDepthOrParallaxAndNotBySightingsFromOnePlace) {
  WorldModel model;
  perception::BalloonEstimate still = At(kA, 7, 12.0);
  still.p_WC = kA - Eigen::Vector3d(12.0, 0.0, 0.0);
  still.vision_range_m = 12.0;
  for (int frame = 0; frame < 30; ++frame)
    model.Update({still}, frame / 30.0);
  ASSERT_EQ(model.balloons().size(), 1u);
  EXPECT_FALSE(model.balloons().front().verified);
  perception::BalloonEstimate agreeing = still;
  agreeing.depth_fused = true;
  model.Update({agreeing}, 1.0);
  EXPECT_TRUE(model.balloons().front().verified);
}

TEST(WorldModel, RejectsBadParallaxParams) {
  WorldModel::Params params;
  params.parallax_refute_ratio = 1.0;
  EXPECT_THROW(WorldModel{params}, std::invalid_argument);
  params = {};
  params.parallax_min_span_deg = 0.0;
  EXPECT_THROW(WorldModel{params}, std::invalid_argument);
  params = {};
  params.parallax_forget_after_s = -1.0;
  EXPECT_THROW(WorldModel{params}, std::invalid_argument);
}

}  // namespace
}  // namespace talon::nodes
