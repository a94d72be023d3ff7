#pragma once

#include <memory>
#include <optional>
#include <string>

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"
#include "control/search/path_follower.hpp"

namespace talon::nodes {

/// Sweeps an area in a lawn-mower pattern at altitude_m and up to speed_m_s, lanes spaced by
/// what the forward camera sees out to detection_range_m. Halted (a balloon pre-empted the
/// search), it resumes where it left off next time, less the stretch of the lane ahead that the
/// camera had already covered across the lane's width (SearchPlan::seen_ahead_m, once
/// seen_from_m of the lane is flown): that stretch is not flown again; SUCCESS when the whole
/// pattern is flown,
/// and the next run starts a fresh sweep. The area is the arena less the search margin unless
/// the `area` port gives one.
class SearchArea : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Lawn-mower search of an area; resumes where it left off after an interruption, less "
      "the stretch ahead the camera had already covered.";
  static bt::PortList Ports();
  SearchArea(std::string name, const bt::NodeConfig& config);
  ~SearchArea() override;

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}
  void Plan();

  bt::Input<double> altitude_m_;
  bt::Input<double> speed_m_s_;
  bt::Input<double> detection_range_m_;
  bt::Input<std::string> area_;
  std::unique_ptr<control::PathFollower> follower_;
  std::string planned_area_;
  double last_tick_s_ = 0.0;
};

}  // namespace talon::nodes
