#include "tools/mission/mission_scorer.hpp"

#include <algorithm>
#include <map>

namespace talon::tools {

MissionScorer::MissionScorer(const sim::Scenario& scenario, const control::Geofence::Params& fence)
    : scenario_(scenario),
      fence_area_(fence.area),
      fence_z_max_m_(fence.z_max_m),
      outside_(scenario.uavs.size(), false),
      failed_(scenario.uavs.size(), false),
      approaches_scored_(scenario.uavs.size(), 0),
      attempts_(scenario.uavs.size(), 0),
      false_approaches_(scenario.uavs.size(), 0) {}

void MissionScorer::Observe(const sim::World& world) {
  for (; events_seen_ < world.events().size(); ++events_seen_) {
    const sim::SimEvent& event = world.events()[events_seen_];
    if (event.kind == sim::SimEvent::Kind::kUavFailure) failed_.at(event.uav_index) = true;
  }
  for (int k = 0; k < world.uav_count(); ++k) {
    const Eigen::Vector3d& p_WB = world.true_state(k).p_WB;
    const double excursion_m =
        std::max(-fence_area_.SignedDistance_m(p_WB.head<2>()), p_WB.z() - fence_z_max_m_);
    const bool outside = excursion_m > 0.0;
    if (outside && !outside_[k]) ++violations_;
    outside_[k] = outside;
    max_excursion_m_ = std::max(max_excursion_m_, excursion_m);
  }
  for (int a = 0; a < world.uav_count(); ++a) {
    if (failed(a)) continue;
    for (int b = a + 1; b < world.uav_count(); ++b) {
      if (failed(b)) continue;
      const double distance_m = (world.true_state(a).p_WB - world.true_state(b).p_WB).norm();
      if (min_separation_m_ < 0.0 || distance_m < min_separation_m_) min_separation_m_ = distance_m;
    }
  }
}

void MissionScorer::ScoreApproaches(const sim::World& world, int uav_index,
                                    const std::vector<nodes::ApproachRecord>& approaches) {
  std::size_t& scored = approaches_scored_.at(uav_index);
  // The aim point is in the vehicle's estimate, whose whole frame is off by the estimate's
  // error (a GNSS bias of a metre moves every belief with it): moved by that error it is
  // where the vehicle flies to in the world.
  const Eigen::Vector3d estimate_error_W =
      world.true_state(uav_index).p_WB - world.estimated_state(uav_index).p_WB;
  for (; scored < approaches.size(); ++scored) {
    const nodes::ApproachRecord& approach = approaches[scored];
    const Eigen::Vector3d p_W_aim = approach.p_W_target + estimate_error_W;
    bool at_a_balloon = false;
    for (int k = 0; k < world.balloon_count(); ++k) {
      const sim::Balloon& balloon = world.balloon(k);
      if (!balloon.popped() && (balloon.p_WT() - p_W_aim).norm() <= kFalseApproachGate_m) {
        at_a_balloon = true;
      }
    }
    ++attempts_[uav_index];
    if (at_a_balloon) continue;
    ++false_approaches_[uav_index];
    for (const sim::DistractorSpec& distractor : world.scenario().distractors) {
      const double reach_m = kFalseApproachGate_m + 0.5 * distractor.size_m;
      if ((distractor.p_W - p_W_aim).norm() <= reach_m) {
        ++distractor_approaches_;
        break;
      }
    }
  }
}

void MissionScorer::ScoreClaims(const sim::World& world,
                                const std::vector<const nodes::MissionRuntime*>& runtimes) {
  std::map<int, int> approaching;  // real balloon index -> UAVs approaching it
  for (int k = 0; k < static_cast<int>(runtimes.size()); ++k) {
    const nodes::MissionContext& mission = runtimes[k]->context();
    if (failed(k) || !mission.approaching() || !mission.current_target()) continue;
    const nodes::BelievedBalloon* target = mission.world_model().Find(*mission.current_target());
    if (target == nullptr) continue;
    int nearest = -1;
    double nearest_m = kSameBalloonGate_m;
    for (int b = 0; b < world.balloon_count(); ++b) {
      const double distance_m = (world.balloon(b).p_WT() - target->p_W).norm();
      if (!world.balloon(b).popped() && distance_m <= nearest_m) {
        nearest = b;
        nearest_m = distance_m;
      }
    }
    if (nearest >= 0) ++approaching[nearest];
  }
  std::set<int> contested;
  for (const auto& [balloon, uavs] : approaching) {
    if (uavs > 1) contested.insert(balloon);
  }
  for (int balloon : contested) {
    if (!contested_.contains(balloon)) ++claim_conflicts_;
  }
  contested_ = std::move(contested);
}

int MissionScorer::balloons_popped(const sim::World& world) const {
  return static_cast<int>(std::count_if(
      world.events().begin(), world.events().end(),
      [](const sim::SimEvent& event) { return event.kind == sim::SimEvent::Kind::kPop; }));
}

bool MissionScorer::crashed(const sim::World& world) const {
  for (int k = 0; k < world.uav_count(); ++k) {
    if (world.true_state(k).crashed && !failed(k)) return true;
  }
  return false;
}

MissionSummary MissionScorer::Summarise(const sim::World& world) const {
  MissionSummary summary;
  summary.scenario = scenario_.source_path.empty() ? scenario_.name : scenario_.source_path;
  summary.seed = scenario_.seed;
  summary.balloons_total = static_cast<int>(scenario_.balloons.size());
  summary.mission_time_s = world.time_s();
  summary.uav_count = world.uav_count();
  summary.uavs.resize(static_cast<std::size_t>(world.uav_count()));
  for (int k = 0; k < world.uav_count(); ++k) {
    UavSummary& uav = summary.uavs[k];
    uav.uav = k;
    uav.name = scenario_.uavs[k].name;
    uav.failed = failed(k);
    uav.attempts = attempts_[k];
    uav.false_approaches = false_approaches_[k];
    summary.uav_failures += uav.failed ? 1 : 0;
  }
  std::vector<double> failed_at_s(static_cast<std::size_t>(world.uav_count()), -1.0);
  for (const sim::SimEvent& event : world.events()) {
    if (event.kind == sim::SimEvent::Kind::kPop) {
      ++summary.balloons_popped;
      summary.pop_times_s.push_back(event.time_s);
      summary.last_pop_time_s = event.time_s;
      if (event.uav_index >= 0) ++summary.uavs[event.uav_index].balloons_popped;
    } else if (event.kind == sim::SimEvent::Kind::kSpikeMiss) {
      ++summary.spike_misses;
    } else if (event.kind == sim::SimEvent::Kind::kUavFailure) {
      failed_at_s[event.uav_index] = event.time_s;
    } else if (event.kind == sim::SimEvent::Kind::kCrash) {
      // A UAV the scenario failed falls: that is the fault injected, not a crash flown.
      if (event.uav_index < 0 || failed_at_s[event.uav_index] < 0.0) ++summary.crashes;
    }
  }
  for (int k = 0; k < world.uav_count(); ++k) {
    summary.attempts += attempts_[k];
    summary.false_approaches += false_approaches_[k];
  }
  summary.distractor_approaches = distractor_approaches_;
  summary.geofence_violations = violations_;
  summary.max_fence_excursion_m = max_excursion_m_;
  summary.min_separation_m = min_separation_m_;
  summary.claim_conflicts = claim_conflicts_;
  return summary;
}

}  // namespace talon::tools
