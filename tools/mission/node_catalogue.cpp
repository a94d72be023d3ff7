#include "tools/mission/node_catalogue.hpp"

#include "nodes/register_mission_nodes.hpp"

namespace talon::tools {

bt::NodeFactory MakeNodeFactory() {
  bt::NodeFactory factory;
  nodes::RegisterMissionNodes(factory);
  return factory;
}

bt::NodeFactory MakeDryRunNodeFactory() {
  bt::NodeFactory mission;
  nodes::RegisterMissionNodes(mission);
  bt::NodeFactory factory;
  const bt::NodeFactory builtins;
  for (const bt::NodeManifest* manifest : mission.Manifests()) {
    if (builtins.Find(manifest->registration_id) != nullptr) continue;
    bt::NodeManifest declared_only = *manifest;
    declared_only.builder = nullptr;
    factory.RegisterManifest(std::move(declared_only));
  }
  return factory;
}

}  // namespace talon::tools
