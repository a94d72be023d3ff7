#include "tools/mission/mission_setup_from_scenario.hpp"

#include <algorithm>

namespace talon::tools {

nodes::MissionSetup MissionSetupFor(const sim::Scenario& scenario, int uav_index,
                                    int balloons_expected) {
  nodes::MissionSetup setup;
  setup.arena =
      control::ConvexPolygon::Box({0.0, 0.0}, {scenario.arena.length_m, scenario.arena.width_m});
  setup.arena_height_m = scenario.arena.height_m;
  const sim::UavSpec& uav = scenario.uavs.at(uav_index);
  setup.p_W_home = Eigen::Vector3d(uav.p_WB.x(), uav.p_WB.y(), 0.0);
  // The take-off zone and the airframe standing on its gear there: known before the flight.
  setup.takeoff_height_m = std::max(uav.p_WB.z(), 0.0);
  setup.time_limit_s = scenario.time_limit_s;
  setup.balloons_expected = balloons_expected;
  return setup;
}

control::TaskManager TaskManagerFor(const sim::Scenario& scenario, const nodes::MissionSetup& setup,
                                    const control::TaskManager::Params& params) {
  const control::ConvexPolygon search_area = setup.arena.Inset(setup.search_margin_m);
  std::vector<Eigen::Vector2d> starts_W;
  for (const sim::UavSpec& uav : scenario.uavs)
    starts_W.push_back(uav.p_WB.head<2>());
  return control::TaskManager(search_area, search_area.LongestEdgeDirection_W(), starts_W, params);
}

}  // namespace talon::tools
