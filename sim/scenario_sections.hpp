#pragma once

#include <tinyxml2.h>

#include "sim/scenario.hpp"
#include "sim/xml_reader.hpp"

/// Readers of the scenario file's sections, shared by scenario_loader.cpp and
/// scenario_uav_reader.cpp only; use LoadScenario.
namespace talon::sim::detail {

/// Every <uav> of the root, with its airframe, autopilot, estimator and sensors.
void ReadUavs(const XmlReader& xml, const tinyxml2::XMLElement& root, Scenario& scenario);
/// One <camera> of a <uav>: its geometry, lens, sensor, exposure and delivery.
CameraSpec ReadCamera(const XmlReader& xml, const tinyxml2::XMLElement& e);
/// <distractor>.
void ReadDistractor(const XmlReader& xml, const tinyxml2::XMLElement& e, Scenario& scenario);
/// <faults>; needs the UAVs read first, as faults name them.
void ReadFaults(const XmlReader& xml, const tinyxml2::XMLElement& e, Scenario& scenario);

}  // namespace talon::sim::detail
