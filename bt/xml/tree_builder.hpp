#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bt/core/node_factory.hpp"
#include "bt/core/tree.hpp"
#include "bt/xml/blackboard_type_check.hpp"
#include "bt/xml/load_options.hpp"
#include "bt/xml/tree_document.hpp"

namespace talon::bt {

/// Turns one tree of a TreeDocument into nodes: numbers them depth-first from 1, builds
/// their configs, resolves every port to a literal or a blackboard entry, compiles scripts,
/// instantiates SubTrees with their scopes, and collects every problem it finds.
class TreeBuilder {
 public:
  TreeBuilder(const NodeFactory& factory, const TreeDocument& document, const LoadOptions& options);

  /// Throws LoadError listing every problem.
  Tree Build(const TreeDefinition& main);
  /// The problems Build would report; empty when the tree is valid.
  std::vector<Diagnostic> Check(const TreeDefinition& main);

 private:
  struct Scope {
    std::shared_ptr<Blackboard> blackboard;
    /// The instance path and '/', in the tree's arena ("" for the main tree).
    std::string_view prefix;
  };

  void BuildTree(const TreeDefinition& main);
  TreeNode* BuildElement(const XmlDocument& document, const XmlElement& element,
                         const Scope& scope);
  TreeNode* BuildSubTree(const XmlDocument& document, const XmlElement& element,
                         const Scope& scope);
  const XmlElement* SingleRootOf(const TreeDefinition& definition);
  const NodeManifest* FindType(const XmlDocument& document, const XmlElement& element,
                               std::string_view& id, std::optional<NodeKind>& explicit_kind);
  NodeConfig& NewConfig(const XmlDocument& document, const XmlElement& element,
                        const NodeManifest& manifest, const Scope& scope, std::string& name);
  void BindPorts(const XmlDocument& document, const XmlElement& element,
                 const NodeManifest& manifest, NodeConfig& config, const std::string& name);
  void BindPort(const XmlDocument& document, const XmlElement& element,
                const XmlAttribute* attribute, std::string_view node_name, PortBinding& binding,
                NodeConfig& config);
  void CompileConditions(const XmlDocument& document, const XmlElement& element,
                         NodeConfig& config);
  void RemapSubTreePorts(const XmlDocument& document, const XmlElement& element,
                         const std::string& tree_id, const Scope& parent, Blackboard& child);
  void AddModelDefaults(const XmlDocument& document, const XmlElement& element,
                        const NodeManifest& model, Blackboard& child);
  bool CheckChildCount(const XmlDocument& document, const XmlElement& element,
                       const NodeManifest& manifest, std::string_view id);
  NodePtr Instantiate(const XmlDocument& document, const XmlElement& element,
                      const NodeManifest& manifest, const NodeConfig& config, std::string&& name);
  void BuildChildren(const XmlDocument& document, const XmlElement& element, const Scope& scope,
                     TreeNode* parent);
  void Report(SourceLocation location, std::string message);

  const NodeFactory& factory_;
  const TreeDocument& document_;
  const LoadOptions& options_;
  Tree tree_;
  std::vector<std::string> subtree_stack_;
  std::vector<Diagnostic> diagnostics_;
  BlackboardTypeCheck key_types_;
  std::vector<std::pair<std::string_view, const NodeManifest*>> type_cache_;
  /// Found once: every SubTree instance needs it.
  const NodeManifest* subtree_manifest_ = nullptr;
  int next_uid_ = 1;
  static constexpr int kMaxDepth = 1000;
  int depth_ = 0;
};

}  // namespace talon::bt
