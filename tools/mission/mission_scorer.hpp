#pragma once

#include <vector>

#include "control/geometry/convex_polygon.hpp"
#include "control/safety/geofence.hpp"
#include "nodes/mission/mission_context.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"
#include "tools/mission/mission_summary.hpp"

namespace talon::tools {

/// Scores a mission against the simulator's truth, as a referee would: pops and crashes from
/// the world's events, geofence violations from where the UAV really was (each exit from the
/// fence counts once), and false approaches from approaches whose aim point had no balloon
/// within kFalseApproachGate_m when the approach began.
class MissionScorer {
 public:
  static constexpr double kFalseApproachGate_m = 1.5;

  MissionScorer(const sim::Scenario& scenario, const control::Geofence::Params& fence);

  /// Call after every world step.
  void Observe(const sim::World& world);
  /// Scores the approaches recorded since the last call against where the balloons are now
  /// (a balloon in wind is not where its pole stands). Call after every mission update.
  void ScoreApproaches(const sim::World& world,
                       const std::vector<nodes::ApproachRecord>& approaches);
  int balloons_popped(const sim::World& world) const;
  bool crashed(const sim::World& world) const;
  /// Every truth-based figure of the summary; the caller adds the mission loop's.
  MissionSummary Summarise(const sim::World& world,
                           const std::vector<nodes::ApproachRecord>& approaches) const;

 private:
  const sim::Scenario& scenario_;
  control::ConvexPolygon fence_area_;
  double fence_z_max_m_;
  std::vector<bool> outside_;
  int violations_ = 0;
  std::size_t approaches_scored_ = 0;
  int false_approaches_ = 0;
  double max_excursion_m_ = 0.0;
};

}  // namespace talon::tools
