#pragma once

#include "bt/core/node_factory.hpp"

namespace talon::nodes {

/// Registers every mission leaf of this library on the factory. A tree built from it ticks
/// only under a MissionRuntime (which lends it the MissionContext); `talon check` and
/// `talon nodes` use the registrations for their ports alone.
void RegisterMissionNodes(bt::NodeFactory& factory);

}  // namespace talon::nodes
