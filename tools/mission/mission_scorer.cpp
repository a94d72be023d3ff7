#include "tools/mission/mission_scorer.hpp"

#include <algorithm>

namespace talon::tools {

MissionScorer::MissionScorer(const sim::Scenario& scenario, const control::Geofence::Params& fence)
    : scenario_(scenario),
      fence_area_(fence.area),
      fence_z_max_m_(fence.z_max_m),
      outside_(scenario.uavs.size(), false) {}

void MissionScorer::Observe(const sim::World& world) {
  for (int k = 0; k < world.uav_count(); ++k) {
    const Eigen::Vector3d& p_WB = world.true_state(k).p_WB;
    const double excursion_m =
        std::max(-fence_area_.SignedDistance_m(p_WB.head<2>()), p_WB.z() - fence_z_max_m_);
    const bool outside = excursion_m > 0.0;
    if (outside && !outside_[k]) ++violations_;
    outside_[k] = outside;
    max_excursion_m_ = std::max(max_excursion_m_, excursion_m);
  }
}

void MissionScorer::ScoreApproaches(const sim::World& world,
                                    const std::vector<nodes::ApproachRecord>& approaches) {
  for (; approaches_scored_ < approaches.size(); ++approaches_scored_) {
    const nodes::ApproachRecord& approach = approaches[approaches_scored_];
    bool at_a_balloon = false;
    for (int k = 0; k < world.balloon_count(); ++k) {
      const sim::Balloon& balloon = world.balloon(k);
      if (!balloon.popped() &&
          (balloon.p_WT() - approach.p_W_target).norm() <= kFalseApproachGate_m) {
        at_a_balloon = true;
      }
    }
    if (!at_a_balloon) ++false_approaches_;
  }
}

int MissionScorer::balloons_popped(const sim::World& world) const {
  return static_cast<int>(std::count_if(
      world.events().begin(), world.events().end(),
      [](const sim::SimEvent& event) { return event.kind == sim::SimEvent::Kind::kPop; }));
}

bool MissionScorer::crashed(const sim::World& world) const {
  for (int k = 0; k < world.uav_count(); ++k) {
    if (world.true_state(k).crashed) return true;
  }
  return false;
}

MissionSummary MissionScorer::Summarise(
    const sim::World& world, const std::vector<nodes::ApproachRecord>& approaches) const {
  MissionSummary summary;
  summary.scenario = scenario_.source_path.empty() ? scenario_.name : scenario_.source_path;
  summary.seed = scenario_.seed;
  summary.balloons_total = static_cast<int>(scenario_.balloons.size());
  summary.mission_time_s = world.time_s();
  for (const sim::SimEvent& event : world.events()) {
    if (event.kind == sim::SimEvent::Kind::kPop) {
      ++summary.balloons_popped;
      summary.pop_times_s.push_back(event.time_s);
      summary.last_pop_time_s = event.time_s;
    } else if (event.kind == sim::SimEvent::Kind::kCrash) {
      ++summary.crashes;
    }
  }
  summary.attempts = static_cast<int>(approaches.size());
  summary.false_approaches = false_approaches_;
  summary.geofence_violations = violations_;
  summary.max_fence_excursion_m = max_excursion_m_;
  return summary;
}

}  // namespace talon::tools
