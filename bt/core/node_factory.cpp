#include "bt/core/node_factory.hpp"

#include <stdexcept>

#include "bt/builtin_nodes.hpp"

namespace talon::bt {

NodeFactory::NodeFactory(BuiltinsTag) {
  RegisterBuiltinNodes(*this);
}

const NodeFactory::ManifestMap& NodeFactory::Builtins() {
  static const NodeFactory builtins{BuiltinsTag{}};
  return builtins.manifests_;
}

NodeFactory::NodeFactory() : builtins_(&Builtins()) {}

void NodeFactory::RegisterManifest(NodeManifest manifest) {
  for (const PortInfo& port : manifest.ports) {
    if (std::string problem = DefaultViolation(port); !problem.empty()) {
      throw std::logic_error("node type '" + manifest.registration_id + "', port '" + port.name +
                             "': " + problem);
    }
  }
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
  if (const auto found = manifests_.find(registration_id); found != manifests_.end()) {
    return &found->second;
  }
  if (builtins_ != nullptr) {
    if (const auto found = builtins_->find(registration_id); found != builtins_->end()) {
      return &found->second;
    }
  }
  return nullptr;
}

std::vector<const NodeManifest*> NodeFactory::Manifests() const {
  std::map<std::string_view, const NodeManifest*> sorted;
  if (builtins_ != nullptr) {
    for (const auto& [id, manifest] : *builtins_)
      sorted[id] = &manifest;
  }
  for (const auto& [id, manifest] : manifests_)
    sorted[id] = &manifest;
  std::vector<const NodeManifest*> all;
  all.reserve(sorted.size());
  for (const auto& [id, manifest] : sorted)
    all.push_back(manifest);
  return all;
}

std::vector<std::string> NodeFactory::RegistrationIds() const {
  std::vector<std::string> ids;
  for (const NodeManifest* manifest : Manifests())
    ids.push_back(manifest->registration_id);
  return ids;
}

void NodeFactory::RegisterScriptEnum(std::string name, std::int64_t value) {
  script_enums_.insert_or_assign(std::move(name), value);
}

}  // namespace talon::bt
