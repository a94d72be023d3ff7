#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "bt/core/condition_node.hpp"
#include "bt/core/control_node.hpp"
#include "bt/core/decorator_node.hpp"
#include "bt/core/node_manifest.hpp"
#include "bt/script/script_enums.hpp"

namespace talon::bt {

/// The catalogue of node types a tree may use. Register a type with its static
/// `Ports()` (optional) and `kDescription` (optional):
///   factory.Register<ApproachWhileInFrame>("ApproachWhileInFrame");
class NodeFactory {
 public:
  /// A factory with every built-in engine node registered. The built-ins are built once per
  /// process and shared, so making a factory is cheap.
  NodeFactory();

  template <typename T>
  void Register(std::string registration_id);

  /// Registers a manifest built by hand (types from a TreeNodesModel, stubs). Replaces a
  /// type of the same ID, built-ins included.
  void RegisterManifest(NodeManifest manifest);
  /// Removes a type registered on this factory (built-ins stay).
  bool Unregister(std::string_view registration_id);

  const NodeManifest* Find(std::string_view registration_id) const;
  /// Every registered type, sorted by ID.
  std::vector<const NodeManifest*> Manifests() const;
  std::vector<std::string> RegistrationIds() const;

  /// Scripting enums, e.g. colours: `factory.RegisterScriptEnum("RED", 0)`.
  void RegisterScriptEnum(std::string name, std::int64_t value);
  const ScriptEnums& script_enums() const { return script_enums_; }

 private:
  struct StringHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view text) const {
      return std::hash<std::string_view>{}(text);
    }
  };
  using ManifestMap = std::unordered_map<std::string, NodeManifest, StringHash, std::equal_to<>>;

  /// Made once: a factory used only to hold the built-in types.
  struct BuiltinsTag {};
  explicit NodeFactory(BuiltinsTag);
  static const ManifestMap& Builtins();

  const ManifestMap* builtins_ = nullptr;
  ManifestMap manifests_;
  ScriptEnums script_enums_;
};

template <typename T>
void NodeFactory::Register(std::string registration_id) {
  NodeManifest manifest;
  manifest.registration_id = std::move(registration_id);
  if constexpr (requires { T::kIsSubTree; }) {
    manifest.kind = NodeKind::kSubTree;
  } else if constexpr (std::is_base_of_v<ConditionNode, T>) {
    manifest.kind = NodeKind::kCondition;
  } else if constexpr (std::is_base_of_v<ControlNode, T>) {
    manifest.kind = NodeKind::kControl;
  } else if constexpr (std::is_base_of_v<DecoratorNode, T>) {
    manifest.kind = NodeKind::kDecorator;
  } else {
    manifest.kind = NodeKind::kAction;
  }
  SetDefaultChildCounts(manifest);
  if constexpr (requires { T::kMinChildren; }) manifest.min_children = T::kMinChildren;
  if constexpr (requires { T::kMaxChildren; }) manifest.max_children = T::kMaxChildren;
  if constexpr (requires { T::Ports(); }) manifest.ports = T::Ports();
  if constexpr (requires { T::kDescription; }) manifest.description = T::kDescription;
  manifest.builder = [](NodeArena& arena, std::string name, const NodeConfig& config) {
    return NodePtr(arena.Make<T>(std::move(name), config));
  };
  RegisterManifest(std::move(manifest));
}

}  // namespace talon::bt
