#pragma once

#include <set>
#include <utility>
#include <vector>

#include "control/safety/geofence.hpp"
#include "nodes/mission/mission_runtime.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"
#include "tools/mission/mission_summary.hpp"

namespace talon::tools {

/// Scores a mission against the simulator's truth, as a referee would: pops and crashes from
/// the world's events, geofence violations from where the UAVs really were (each exit from
/// the fence counts once), and false approaches from approaches whose aim point (moved by the
/// vehicle's estimation error, to where it really flies) had no balloon within
/// kFalseApproachGate_m when the approach began. With several UAVs also: the least
/// distance between two of them (a UAV whose failure the scenario injects is out from then
/// on, and its fall is no crash), and claim conflicts: episodes of two UAVs flying the
/// terminal approach at one real balloon at once.
class MissionScorer {
 public:
  static constexpr double kFalseApproachGate_m = 1.5;
  /// A target belief within this of a real balloon is taken to be that balloon.
  static constexpr double kSameBalloonGate_m = 3.0;

  MissionScorer(const sim::Scenario& scenario, const control::Geofence::Params& fence);

  /// Call after every world step.
  void Observe(const sim::World& world);
  /// Scores UAV k's approaches recorded since the last call against where the balloons are
  /// now (a balloon in wind is not where its pole stands). Call after every mission update.
  void ScoreApproaches(const sim::World& world, int uav_index,
                       const std::vector<nodes::ApproachRecord>& approaches);
  /// Looks for two UAVs approaching one balloon. Call after every mission update.
  void ScoreClaims(const sim::World& world,
                   const std::vector<const nodes::MissionRuntime*>& runtimes);
  int balloons_popped(const sim::World& world) const;
  /// A UAV crashed that was not failed on purpose.
  bool crashed(const sim::World& world) const;
  /// The scenario failed this UAV (its uav_failure fault) by now; a crash is no failure.
  bool failed(int uav_index) const { return failed_.at(uav_index); }
  /// Every truth-based figure of the summary; the caller adds the mission loop's.
  MissionSummary Summarise(const sim::World& world) const;

 private:
  const sim::Scenario& scenario_;
  control::ConvexPolygon fence_area_;
  double fence_z_max_m_;
  std::vector<bool> outside_;
  std::vector<bool> failed_;
  std::size_t events_seen_ = 0;
  int violations_ = 0;
  std::vector<std::size_t> approaches_scored_;
  std::vector<int> attempts_;
  std::vector<int> false_approaches_;
  /// Approaches at a distractor (a false approach whose target lay on one).
  int distractor_approaches_ = 0;
  double max_excursion_m_ = 0.0;
  double min_separation_m_ = -1.0;
  std::set<int> contested_;  ///< Balloons two UAVs approach right now.
  int claim_conflicts_ = 0;
};

}  // namespace talon::tools
