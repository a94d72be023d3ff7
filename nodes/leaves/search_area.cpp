#include "nodes/leaves/search_area.hpp"

#include <stdexcept>

#include "bt/core/errors.hpp"
#include "bt/core/port_info.hpp"
#include "control/search/search_plan.hpp"
#include "nodes/leaves/mission_leaf.hpp"
#include "nodes/leaves/polygon_text.hpp"

namespace talon::nodes {

bt::PortList SearchArea::Ports() {
  return {bt::InputPort<double>("altitude_m", "4.0", "search altitude"),
          bt::InputPort<double>("speed_m_s", "2.0", "search speed").Positive(),
          bt::InputPort<double>("detection_range_m", "10.0",
                                "range out to which the camera finds a balloon; sets the lanes")
              .Positive(),
          bt::InputPort<std::string>("area", "",
                                     "polygon 'x,y; x,y; ...' in metres; empty: the arena less "
                                     "the search margin")};
}

SearchArea::SearchArea(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      altitude_m_(config, "altitude_m"),
      speed_m_s_(config, "speed_m_s"),
      detection_range_m_(config, "detection_range_m"),
      area_(config, "area") {}

SearchArea::~SearchArea() = default;

void SearchArea::Plan() {
  MissionContext& mission = MissionOf(*this);
  control::SearchPlan::Request request;
  const std::string area_text = area_.TryGet().value_or("");
  if (area_text.empty()) {
    request.arena = mission.setup().arena;
    request.margin_m = mission.setup().search_margin_m;
  } else {
    request.arena = ParsePolygonText(area_text);
    request.margin_m = 0.0;
    request.clearance_m = 0.0;
  }
  request.altitude_m = altitude_m_.Get();
  request.z_min_m = 0.5;
  request.z_max_m = mission.setup().arena_height_m;
  const perception::CameraIntrinsics& camera = mission.description().forward_camera;
  request.camera.width_px = camera.width_px;
  request.camera.height_px = camera.height_px;
  request.camera.hfov_rad = camera.HorizontalFov_rad();
  request.camera.detection_range_m = detection_range_m_.Get();
  request.follower.speed_max_m_s = speed_m_s_.Get();
  request.p_W_start = mission.pose().p_WB.head<2>();
  request.coverage_cell_m = 1.0;  // the figures are for `talon plan`; a leaf needs the path
  try {
    const control::SearchPlan plan = control::SearchPlan::Make(request);
    control::PathFollower::Params follower = request.follower;
    follower.seen_ahead_m = plan.seen_ahead_m;
    follower.seen_from_m = plan.seen_from_m;
    follower_ = std::make_unique<control::PathFollower>(plan.path, follower);
    mission.SetSearchArea(plan.search_area);
  } catch (const std::invalid_argument& error) {
    throw bt::RuntimeError(std::string("cannot plan the search: ") + error.what());
  }
  planned_area_ = area_text;
}

bt::NodeStatus SearchArea::OnStart() {
  MissionContext& mission = MissionOf(*this);
  mission.SetCurrentTarget(std::nullopt);
  if (follower_ == nullptr || follower_->Finished() ||
      area_.TryGet().value_or("") != planned_area_) {
    Plan();
  } else {
    follower_->ResumeFrom(mission.state());
  }
  last_tick_s_ = now_s() - mission.tick_period_s();
  return OnRunning();
}

bt::NodeStatus SearchArea::OnRunning() {
  MissionContext& mission = MissionOf(*this);
  const double dt_s = std::max(now_s() - last_tick_s_, 1e-3);
  last_tick_s_ = now_s();
  const control::PathFollower::Output out = follower_->Step(mission.state(), dt_s);
  if (out.finished) return bt::NodeStatus::kSuccess;
  mission.Command(out.command);
  mission.SetSearching(true);
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
