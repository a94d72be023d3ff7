#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "bt/blackboard/entry.hpp"
#include "bt/core/errors.hpp"
#include "bt/core/port_info.hpp"
#include "bt/xml/xml_document.hpp"

namespace talon::bt {

/// One port of one node naming a blackboard key, as the loader met it. Only pointers and
/// offsets: a key's location is worked out when a clash is reported, not for every port.
struct KeyUse {
  const PortInfo* port = nullptr;
  /// The node type's registration ID, from its manifest.
  std::string_view node_type;
  /// The node's name; empty when it is named after its type (or not named).
  std::string_view node_name;
  /// `{key}` as written in the XML, or the port's default.
  std::string_view reference;
  bool by_default = false;
  const XmlDocument* document = nullptr;
  /// The attribute's offset, or the element's when the key is the port's default.
  std::uint32_t offset = 0;
};

/// Infers each blackboard key's type from the ports that name it while a tree loads, and
/// finds the ports that disagree, before the first tick. Keys are told apart by the entry
/// they resolve to, so SubTree remapping, `_autoremap` and `@key` are followed and keys
/// private to a subtree stay apart, exactly as the ports will be bound.
///
/// The rules mirror what BehaviorTree.CPP 4 checks in createTree, so every tree it loads
/// loads here:
/// - Ports of any type (SetBlackboard's, untyped TreeNodesModel ports) and std::string ports
///   agree with every port: text is the universal carrier, each reader converts it.
/// - The first port to name a key types it. When that port is of any type or a string, or
///   the key is given a literal by its SubTree, the key stays open and no port clashes on it
///   (BehaviorTree.CPP then keeps the entry untyped or a string, and converts on each read).
/// - Otherwise every later typed, non-string port must have the first one's type exactly
///   (int and unsigned are different types, as they are in BehaviorTree.CPP).
/// Values put on the blackboard before the tree runs are not known here; only ports clash.
class BlackboardTypeCheck {
 public:
  /// The SubTree gives `entry` a literal before any port names it: the key stays open.
  void GiveLiteral(const Entry& entry);
  /// Records `use` of `entry`; the problem, at `use`, when it clashes with the port that typed
  /// the key.
  std::optional<Diagnostic> Use(const Entry& entry, const KeyUse& use);

 private:
  struct KeyTyping {
    /// Set while the key is typed: the port that typed it.
    std::optional<KeyUse> typed_by;
  };
  std::unordered_map<const Entry*, KeyTyping> keys_;
};

}  // namespace talon::bt
