#include "sim/ground_truth_log.hpp"

#include <cstdio>

namespace talon::sim {
namespace {

std::string Number(double value) {
  char buffer[64];
  // Round -0.000000 to 0 so the sign of a vanishing value cannot differ between runs.
  if (value > -5e-7 && value < 5e-7) value = 0.0;
  std::snprintf(buffer, sizeof(buffer), "%.6f", value);
  return buffer;
}

std::string Vector(const Eigen::Vector3d& v) {
  return "[" + Number(v.x()) + "," + Number(v.y()) + "," + Number(v.z()) + "]";
}

std::string Quaternion(const Eigen::Quaterniond& q) {
  return "[" + Number(q.w()) + "," + Number(q.x()) + "," + Number(q.y()) + "," + Number(q.z()) +
         "]";
}

}  // namespace

std::string GroundTruthLog::FormatSnapshot(const GroundTruth& truth) {
  std::string line =
      "{\"t\":" + Number(truth.time_s) + ",\"wind\":" + Vector(truth.v_wind_W) + ",\"uavs\":[";
  for (std::size_t i = 0; i < truth.uavs.size(); ++i) {
    const GroundTruth::Uav& uav = truth.uavs[i];
    line += (i > 0 ? "," : "") + std::string("{\"name\":\"") + uav.name +
            "\",\"p_WB\":" + Vector(uav.p_WB) + ",\"v_WB\":" + Vector(uav.v_WB) +
            ",\"q_WB\":" + Quaternion(uav.q_WB) +
            ",\"crashed\":" + (uav.crashed ? "true" : "false") + "}";
  }
  line += "],\"balloons\":[";
  for (std::size_t i = 0; i < truth.balloons.size(); ++i) {
    const GroundTruth::Balloon& balloon = truth.balloons[i];
    line += (i > 0 ? "," : "") + std::string("{\"id\":") + std::to_string(balloon.id) +
            ",\"p_WT\":" + Vector(balloon.p_WT) +
            ",\"popped\":" + (balloon.popped ? "true" : "false") + "}";
  }
  return line + "]}";
}

std::string GroundTruthLog::FormatEvent(const SimEvent& event) {
  return "{\"t\":" + Number(event.time_s) + ",\"event\":\"" +
         std::string(SimEvent::KindName(event.kind)) +
         "\",\"uav\":" + std::to_string(event.uav_index) +
         ",\"balloon\":" + std::to_string(event.balloon_id) +
         ",\"other_uav\":" + std::to_string(event.other_uav_index) + ",\"cause\":\"" +
         std::string(SimEvent::CauseName(event.cause)) + "\"}";
}

}  // namespace talon::sim
