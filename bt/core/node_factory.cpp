#include "bt/core/node_factory.hpp"

#include "bt/builtin_nodes.hpp"

namespace talon::bt {

NodeFactory::NodeFactory() { RegisterBuiltinNodes(*this); }

void NodeFactory::RegisterManifest(NodeManifest manifest) {
  std::string id = manifest.registration_id;
  manifests_.insert_or_assign(std::move(id), std::move(manifest));
}

bool NodeFactory::Unregister(std::string_view registration_id) {
  const auto found = manifests_.find(registration_id);
  if (found == manifests_.end()) return false;
  manifests_.erase(found);
  return true;
}

const NodeManifest* NodeFactory::Find(std::string_view registration_id) const {
  const auto found = manifests_.find(registration_id);
  return found == manifests_.end() ? nullptr : &found->second;
}

std::vector<const NodeManifest*> NodeFactory::Manifests() const {
  std::vector<const NodeManifest*> all;
  all.reserve(manifests_.size());
  for (const auto& [id, manifest] : manifests_) all.push_back(&manifest);
  return all;
}

std::vector<std::string> NodeFactory::RegistrationIds() const {
  std::vector<std::string> ids;
  ids.reserve(manifests_.size());
  for (const auto& [id, manifest] : manifests_) ids.push_back(id);
  return ids;
}

void NodeFactory::RegisterScriptEnum(std::string name, std::int64_t value) {
  script_enums_.insert_or_assign(std::move(name), value);
}

}  // namespace talon::bt
