#include "tools/mission/world_record.hpp"

#include <cmath>

#include "control/frames/attitude.hpp"

namespace talon::tools {
namespace {

nlohmann::json Point(const Eigen::Vector3d& p) {
  // Centimetres are enough for a map and keep the trace small.
  return {std::round(p.x() * 100.0) / 100.0, std::round(p.y() * 100.0) / 100.0,
          std::round(p.z() * 100.0) / 100.0};
}

double YawOf(const Eigen::Quaterniond& q_WB) {
  const double yaw_rad =
      control::Attitude::YawOf(control::Rotation<control::World, control::Body>(q_WB));
  return std::round(yaw_rad * 1000.0) / 1000.0;
}

std::string ColourText(const sim::Colour& colour) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", colour.r & 0xff, colour.g & 0xff,
                colour.b & 0xff);
  return text;
}

}  // namespace

nlohmann::json WorldRecord(const sim::World& world,
                           const std::vector<const nodes::MissionRuntime*>& runtimes) {
  const sim::GroundTruth truth = world.ground_truth();
  nlohmann::json uavs = nlohmann::json::array();
  for (int k = 0; k < static_cast<int>(truth.uavs.size()); ++k) {
    const sim::GroundTruth::Uav& uav = truth.uavs[k];
    const sim::EstimatedState& estimate = world.estimated_state(k);
    const char* state = uav.crashed ? "crashed" : uav.motors_off ? "failed" : "flying";
    uavs.push_back({{"uav", k},
                    {"name", uav.name},
                    {"p", Point(uav.p_WB)},
                    {"yaw", YawOf(uav.q_WB)},
                    {"p_est", Point(estimate.p_WB)},
                    {"state", state}});
  }
  nlohmann::json balloons = nlohmann::json::array();
  for (const sim::GroundTruth::Balloon& balloon : truth.balloons) {
    balloons.push_back({{"id", balloon.id},
                        {"p", Point(balloon.p_WT)},
                        {"colour", ColourText(balloon.colour)},
                        {"popped", balloon.popped}});
  }
  nlohmann::json beliefs = nlohmann::json::array();
  nlohmann::json detections = nlohmann::json::array();
  nlohmann::json targets = nlohmann::json::array();
  nlohmann::json search_areas = nlohmann::json::array();
  for (int k = 0; k < static_cast<int>(runtimes.size()); ++k) {
    const nodes::MissionContext& mission = runtimes[k]->context();
    for (const nodes::BelievedBalloon& belief : mission.world_model().balloons()) {
      beliefs.push_back({{"uav", k},
                         {"id", belief.id},
                         {"p", Point(belief.p_W)},
                         {"sigma_m", std::round(belief.sigma_m * 100.0) / 100.0},
                         {"attempts", belief.attempts},
                         {"popped", belief.popped},
                         {"refuted", belief.refuted},
                         {"in_view", belief.in_view}});
    }
    for (const perception::BalloonEstimate& estimate : mission.estimates()) {
      detections.push_back(
          {{"uav", k},
           {"p", Point(estimate.p_WT)},
           {"box",
            {std::round(estimate.box_px.x), std::round(estimate.box_px.y),
             std::round(estimate.box_px.width), std::round(estimate.box_px.height)}},
           {"confirmed", estimate.confirmed},
           {"depth_fused", estimate.depth_fused},
           {"depth_refuted", estimate.depth_refuted}});
    }
    const control::VelocityCommand& command = runtimes[k]->last_command();
    uavs[k]["cmd"] = {std::round(command.v_WB.x() * 100.0) / 100.0,
                      std::round(command.v_WB.y() * 100.0) / 100.0,
                      std::round(command.v_WB.z() * 100.0) / 100.0,
                      std::round(command.yaw_rate_rad_s * 1000.0) / 1000.0};
    const Eigen::Vector2d wind_W_m_s = mission.wind().wind_W_m_s();
    uavs[k]["wind"] = {std::round(wind_W_m_s.x() * 100.0) / 100.0,
                       std::round(wind_W_m_s.y() * 100.0) / 100.0};
    if (const auto downwind_W = mission.downwind_W()) {
      uavs[k]["downwind"] = {std::round(downwind_W->x() * 100.0) / 100.0,
                             std::round(downwind_W->y() * 100.0) / 100.0};
    }
    if (!runtimes[k]->last_fence_reason().empty()) {
      uavs[k]["fence"] = runtimes[k]->last_fence_reason();
    }
    if (mission.current_target())
      targets.push_back({{"uav", k}, {"id", *mission.current_target()}});
    if (mission.search_area()) {
      nlohmann::json polygon = nlohmann::json::array();
      for (const Eigen::Vector2d& corner : mission.search_area()->corners_W()) {
        polygon.push_back({corner.x(), corner.y()});
      }
      search_areas.push_back({{"uav", k}, {"polygon", polygon}});
    }
  }
  return {{"type", "world"},    {"t", std::round(world.time_s() * 1000.0) / 1000.0},
          {"uavs", uavs},       {"balloons", balloons},
          {"beliefs", beliefs}, {"detections", detections},
          {"targets", targets}, {"search_areas", search_areas}};
}

nlohmann::json EventRecord(const sim::SimEvent& event) {
  nlohmann::json record = {{"type", "event"},
                           {"t", std::round(event.time_s * 1000.0) / 1000.0},
                           {"kind", std::string(sim::SimEvent::KindName(event.kind))},
                           {"uav", event.uav_index}};
  if (event.balloon_id >= 0) record["balloon"] = event.balloon_id;
  if (event.cause != sim::SimEvent::Cause::kNone) {
    record["cause"] = std::string(sim::SimEvent::CauseName(event.cause));
  }
  if (event.other_uav_index >= 0) record["other_uav"] = event.other_uav_index;
  return record;
}

}  // namespace talon::tools
