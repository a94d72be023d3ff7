#include "sim/snapshot.hpp"

#include <stdexcept>
#include <vector>

#include "sim/world.hpp"
#include "sim/xml_reader.hpp"

namespace talon::sim {

CameraFrame TakeSnapshot(const Scenario& scenario, const SnapshotRequest& request) {
  const int uav_count = static_cast<int>(scenario.uavs.size());
  if (request.uav_index < 0 || request.uav_index >= uav_count) {
    throw std::invalid_argument("UAV " + std::to_string(request.uav_index) +
                                " is not in the scenario; expected 0 to " +
                                std::to_string(uav_count - 1));
  }
  const std::vector<CameraSpec>& cameras = scenario.uavs[request.uav_index].cameras;
  std::vector<std::string> names;
  int camera_index = -1;
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    names.push_back(cameras[c].name);
    if (cameras[c].name == request.camera) camera_index = static_cast<int>(c);
  }
  if (camera_index < 0) {
    throw std::invalid_argument(
        "UAV " + std::to_string(request.uav_index) + " has no camera '" + request.camera + "'" +
        (names.empty() ? std::string("")
                       : "; did you mean '" + XmlReader::Nearest(request.camera, names) + "'?"));
  }
  if (request.time_s < 0.0) throw std::invalid_argument("the snapshot time must be >= 0 s");
  World world(scenario);
  world.SetSensorsEnabled(false);
  world.StepFor(request.time_s);
  return world.RenderCamera(request.uav_index, camera_index);
}

}  // namespace talon::sim
