#include "bt/xml/tree_builder.hpp"

#include <algorithm>
#include <charconv>

#include "bt/actions/stub_leaf.hpp"
#include "bt/controls/sequence.hpp"
#include "bt/core/node_conditions.hpp"
#include "bt/decorators/pass_through.hpp"
#include "bt/decorators/subtree_node.hpp"
#include "bt/script/script_syntax_error.hpp"

namespace talon::bt {
namespace {

constexpr std::string_view kExplicitElements[] = {"Action", "Condition", "Control", "Decorator"};

bool IsConditionAttribute(std::string_view name) {
  for (std::string_view known : NodeConditions::kPreAttributes) {
    if (name == known) return true;
  }
  for (std::string_view known : NodeConditions::kPostAttributes) {
    if (name == known) return true;
  }
  return false;
}

// Attributes Groot2 writes for its own use; they carry no meaning for the engine.
bool IsEditorAttribute(std::string_view name) {
  return name == "_description" || name == "_uid" || name == "_fullpath";
}

// An attribute of <SubTree> that gives a port of its tree: anything but the SubTree's own
// attributes (ID, name, scripts, editor data, _autoremap and other '_' names).
bool IsSubTreePortAttribute(std::string_view name) {
  return name != "ID" && name != "name" && !name.empty() && name.front() != '_';
}

std::vector<std::string> SpecialAttributeNames() {
  std::vector<std::string> names = {"name", "ID", "_description", "_autoremap"};
  for (std::string_view name : NodeConditions::kPreAttributes)
    names.emplace_back(name);
  for (std::string_view name : NodeConditions::kPostAttributes)
    names.emplace_back(name);
  return names;
}

std::string ChildCountText(int count) {
  return std::to_string(count) + (count == 1 ? " child" : " children");
}

std::string PortNames(const NodeManifest& manifest) {
  std::string names;
  for (const PortInfo& port : manifest.ports)
    names += (names.empty() ? "" : ", ") + port.name;
  return names.empty() ? "it has no ports" : "its ports: " + names;
}

// A literal given to a SubTree port with no declared type: an integer, a number, or text.
Value InferLiteral(std::string_view text) {
  std::string ignored;
  std::int64_t integer = 0;
  if (detail::ParseInt64(text, integer, ignored)) return Value(integer);
  double real = 0.0;
  if (detail::ParseDouble(text, real, ignored)) return Value(real);
  return Value(std::string(text));
}

}  // namespace

TreeBuilder::TreeBuilder(const NodeFactory& factory, const TreeDocument& document,
                         const LoadOptions& options)
    : factory_(factory), document_(document), options_(options) {}

Tree TreeBuilder::Build(const TreeDefinition& main) {
  BuildTree(main);
  if (!diagnostics_.empty()) throw LoadError(std::move(diagnostics_));
  return std::move(tree_);
}

std::vector<Diagnostic> TreeBuilder::Check(const TreeDefinition& main) {
  BuildTree(main);
  return std::move(diagnostics_);
}

void TreeBuilder::Report(SourceLocation location, std::string message) {
  diagnostics_.push_back(Diagnostic{std::move(location), std::move(message)});
}

void TreeBuilder::BuildTree(const TreeDefinition& main) {
  tree_.main_tree_id_ = main.id;
  tree_.source_xml_ = main.document->shared_text();
  tree_.source_file_ = main.document->file();
  auto root_blackboard = Blackboard::Create();
  tree_.scopes_.push_back(root_blackboard);
  tree_.subtrees_.push_back(SubtreeInstance{"", main.id, root_blackboard.get()});
  const XmlElement* root = SingleRootOf(main);
  if (root == nullptr) return;
  subtree_stack_.push_back(main.id);
  BuildElement(*main.document, *root, Scope{root_blackboard, ""});
  subtree_stack_.pop_back();
  if (diagnostics_.empty() && tree_.nodes_.empty()) {
    Report(main.document->LocationOf(*main.element), "tree '" + main.id + "' has no nodes");
  }
}

const XmlElement* TreeBuilder::SingleRootOf(const TreeDefinition& definition) {
  const XmlElement& element = *definition.element;
  if (element.child_count != 1) {
    Report(definition.document->LocationOf(element),
           "BehaviorTree '" + definition.id + "' must have exactly 1 child (its root node), has " +
               std::to_string(element.child_count));
    return nullptr;
  }
  return &definition.document->element(element.first_child);
}

const NodeManifest* TreeBuilder::FindType(const XmlDocument& document, const XmlElement& element,
                                          std::string_view& id,
                                          std::optional<NodeKind>& explicit_kind) {
  const bool is_explicit = std::find(std::begin(kExplicitElements), std::end(kExplicitElements),
                                     element.name) != std::end(kExplicitElements);
  if (is_explicit) {
    explicit_kind = ParseNodeKind(element.name);
    const XmlAttribute* id_attribute = document.FindAttribute(element, "ID");
    if (id_attribute == nullptr || id_attribute->value.empty()) {
      Report(document.LocationOf(element),
             "<" + std::string(element.name) + "> needs an ID attribute naming the node type");
      return nullptr;
    }
    id = id_attribute->value;
  } else {
    id = element.name;
  }
  // A tree uses few distinct types many times: remember them instead of hashing each use.
  for (const auto& [known_id, known] : type_cache_) {
    if (known_id == id) return known;
  }
  if (const NodeManifest* manifest = factory_.Find(id)) {
    type_cache_.emplace_back(id, manifest);
    return manifest;
  }
  if (auto model = document_.models().find(id); model != document_.models().end()) {
    if (model->second.kind != NodeKind::kSubTree) {
      for (const auto& owned : tree_.model_manifests_) {
        if (owned->registration_id == id) return owned.get();
      }
      return tree_.model_manifests_.emplace_back(std::make_unique<NodeManifest>(model->second))
          .get();
    }
  }
  if (document_.FindTree(id) != nullptr) {
    Report(document.LocationOf(element),
           "'" + std::string(id) + "' is a BehaviorTree, not a node type; use <SubTree ID=\"" +
               std::string(id) + "\"/>");
    return nullptr;
  }
  std::vector<std::string> candidates = factory_.RegistrationIds();
  for (const auto& [model_id, model] : document_.models())
    candidates.push_back(model_id);
  Report(document.LocationOf(element),
         "unknown node type '" + std::string(id) + "'" + DidYouMean(std::string(id), candidates));
  return nullptr;
}

NodeConfig& TreeBuilder::NewConfig(const XmlDocument& document, const XmlElement& element,
                                   const NodeManifest& manifest, const Scope& scope,
                                   std::string& name) {
  NodeConfig& config = tree_.NewConfig();
  config.uid = next_uid_++;
  config.manifest = &manifest;
  config.kind = manifest.kind;
  config.blackboard = scope.blackboard.get();
  config.context = tree_.context_.get();
  config.script_enums = &factory_.script_enums();
  const XmlAttribute* name_attribute = document.FindAttribute(element, "name");
  name = name_attribute != nullptr ? std::string(name_attribute->value) : manifest.registration_id;
  // BehaviorTree.CPP's convention: a node named after its type (or not named at all) gets its
  // uid in the path, so paths stay unique. Built in one allocation at most.
  char uid_text[16];
  std::size_t uid_length = 0;
  if (name == manifest.registration_id) {
    uid_text[0] = ':';
    uid_text[1] = ':';
    uid_length = static_cast<std::size_t>(
        std::to_chars(uid_text + 2, uid_text + sizeof(uid_text), config.uid).ptr - uid_text);
  }
  config.path =
      tree_.arena_->Concatenate({scope.prefix, name, std::string_view(uid_text, uid_length)});
  return config;
}

void TreeBuilder::BindPorts(const XmlDocument& document, const XmlElement& element,
                            const NodeManifest& manifest, NodeConfig& config,
                            const std::string& name) {
  const std::size_t port_count = manifest.ports.size();
  config.ports = tree_.arena_->MakeArray<PortBinding>(port_count);
  // Small fixed buffer (only the used part is cleared): no node type has more ports.
  constexpr std::size_t kMaxPorts = 32;
  const XmlAttribute* given[kMaxPorts];
  std::fill_n(given, std::min(port_count, kMaxPorts), nullptr);
  const bool is_explicit = element.name != manifest.registration_id;
  for (const XmlAttribute& attribute : document.attributes(element)) {
    if (attribute.name == "name" || (is_explicit && attribute.name == "ID")) continue;
    if (attribute.name.front() == '_') {
      if (IsConditionAttribute(attribute.name) || IsEditorAttribute(attribute.name)) continue;
      Report(document.LocationOf(attribute),
             "unknown attribute '" + std::string(attribute.name) + "' on " +
                 manifest.registration_id +
                 DidYouMean(std::string(attribute.name), SpecialAttributeNames()));
      continue;
    }
    std::size_t index = 0;
    while (index < port_count && manifest.ports[index].name != attribute.name)
      ++index;
    if (index == port_count) {
      std::vector<std::string> names;
      for (const PortInfo& port : manifest.ports)
        names.push_back(port.name);
      Report(document.LocationOf(attribute),
             "unknown port '" + std::string(attribute.name) + "' on " + manifest.registration_id +
                 DidYouMean(std::string(attribute.name), names) + " (" + PortNames(manifest) + ")");
      continue;
    }
    if (index < kMaxPorts) given[index] = &attribute;
  }
  // A node named after its type is known by its type alone; a name is the end of its path
  // (the path lives in the tree's arena, the name is moved into the node).
  const std::string_view node_name = name == manifest.registration_id
                                         ? std::string_view()
                                         : config.path.substr(config.path.size() - name.size());
  for (std::size_t index = 0; index < port_count; ++index) {
    const PortInfo& port = manifest.ports[index];
    PortBinding& binding = config.ports[index];
    binding.port = &port;
    const XmlAttribute* attribute = index < kMaxPorts ? given[index] : nullptr;
    if (attribute == nullptr && !port.default_text) {
      if (port.required()) {
        Report(document.LocationOf(element),
               "missing required port '" + port.name + "' on " + manifest.registration_id + " '" +
                   name + "'" + (port.type_name.empty() ? "" : " (" + port.type_name + ")") +
                   (port.description.empty() ? "" : ": " + port.description));
      }
      continue;
    }
    BindPort(document, element, attribute, node_name, binding, config);
  }
}

void TreeBuilder::BindPort(const XmlDocument& document, const XmlElement& element,
                           const XmlAttribute* attribute, std::string_view node_name,
                           PortBinding& binding, NodeConfig& config) {
  const PortInfo& port = *binding.port;
  // The document goes with the load (decoded values included), the arena stays with the tree.
  binding.text = attribute ? tree_.arena_->Concatenate({attribute->value})
                           : std::string_view(*port.default_text);
  auto location = [&] {
    return attribute ? document.LocationOf(*attribute) : document.LocationOf(document.root());
  };
  const std::string& type_id = config.registration_id();
  if (IsBlackboardReference(binding.text)) {
    const std::string_view key = ReferencedKey(binding.text, port.name);
    Entry& entry = config.blackboard->Resolve(key);
    binding.entry = &entry;
    const KeyUse use{&port,
                     type_id,
                     node_name,
                     binding.text,
                     attribute == nullptr,
                     &document,
                     attribute ? attribute->name_offset : element.offset};
    if (std::optional<Diagnostic> clash = key_types_.Use(entry, use)) {
      diagnostics_.push_back(std::move(*clash));
    }
    // Scripts and SetBlackboard convert what they write into the first typed port's type.
    // String ports read any value through its text form, so they declare nothing (as in
    // BehaviorTree.CPP, where a script may still make the entry an integer).
    if (port.type == nullptr || port.type == &TypeOf<std::string>()) return;
    if (entry.declared_type() == nullptr) entry.Declare(*port.type);
    return;
  }
  if (port.direction == PortDirection::kOutput) {
    Report(location(), "output port '" + port.name + "' of " + type_id +
                           " must name a blackboard key, like \"{" + port.name + "}\"; got \"" +
                           std::string(binding.text) + "\"");
    return;
  }
  if (port.type == nullptr) {
    binding.literal = Value(std::string(binding.text));
    return;
  }
  std::string error;
  binding.literal = Value::Parse(*port.type, binding.text, error);
  if (binding.literal.empty()) {
    Report(location(), "port '" + port.name + "' of " + type_id + " expects " +
                           std::string(port.type->name) + ": " + error);
    return;
  }
  // Defaults need no check here: NodeFactory refuses a type whose default breaks its own
  // constraint. A `{key}` is checked when the node reads it (Input<T>), with the same words.
  if (attribute != nullptr && !port.constraint.Admits(binding.literal)) {
    Report(location(), "port '" + port.name + "' of " + type_id + " '" + std::string(config.path) +
                           "' " + port.constraint.Violation(binding.literal));
  }
}

void TreeBuilder::CompileConditions(const XmlDocument& document, const XmlElement& element,
                                    NodeConfig& config) {
  bool any = false;
  for (const XmlAttribute& attribute : document.attributes(element)) {
    any = any || attribute.name.front() == '_';
  }
  if (!any) return;
  std::shared_ptr<NodeConditions> conditions;
  auto compile = [&](std::string_view attribute_name, Script& script) {
    const XmlAttribute* attribute = document.FindAttribute(element, attribute_name);
    if (attribute == nullptr) return;
    try {
      script = Script::Compile(attribute->value, *config.blackboard, factory_.script_enums());
    } catch (const ScriptSyntaxError& error) {
      Report(document.LocationInValue(*attribute, error.column()),
             "script syntax error in " + std::string(attribute_name) + ": " + error.detail());
    }
  };
  for (const XmlAttribute& attribute : document.attributes(element)) {
    if (!IsConditionAttribute(attribute.name)) continue;
    if (!conditions) conditions = std::make_shared<NodeConditions>();
  }
  if (!conditions) return;
  for (int i = 0; i < NodeConditions::kPreCount; ++i) {
    compile(NodeConditions::kPreAttributes[i], conditions->pre[i]);
  }
  for (int i = 0; i < NodeConditions::kPostCount; ++i) {
    compile(NodeConditions::kPostAttributes[i], conditions->post[i]);
  }
  config.conditions = std::move(conditions);
}

bool TreeBuilder::CheckChildCount(const XmlDocument& document, const XmlElement& element,
                                  const NodeManifest& manifest, std::string_view id) {
  const int count = element.child_count;
  const int low = manifest.min_children;
  const int high = manifest.max_children;
  if (count >= low && (high < 0 || count <= high)) return true;
  std::string expected;
  if (high == 0) {
    expected = "takes no children (it is " + std::string(ToString(manifest.kind)) + ")";
  } else if (low == high) {
    expected = "takes exactly " + ChildCountText(low);
  } else if (high < 0) {
    expected = "needs at least " + ChildCountText(low);
  } else {
    expected = "takes " + std::to_string(low) + " to " + ChildCountText(high);
  }
  Report(document.LocationOf(element),
         std::string(id) + " " + expected + ", has " + std::to_string(count));
  return false;
}

NodePtr TreeBuilder::Instantiate(const XmlDocument& document, const XmlElement& element,
                                 const NodeManifest& manifest, const NodeConfig& config,
                                 std::string&& name) {
  NodeArena& arena = *tree_.arena_;
  const auto stub = options_.stubs.find(manifest.registration_id);
  const bool is_leaf = manifest.kind == NodeKind::kAction || manifest.kind == NodeKind::kCondition;
  try {
    if (stub != options_.stubs.end() && is_leaf) {
      return NodePtr(arena.Make<StubLeaf>(std::move(name), config, stub->second));
    }
    if (manifest.builder != nullptr) return manifest.builder(arena, std::move(name), config);
    if (!options_.stub_unimplemented) {
      Report(document.LocationOf(element),
             "node type '" + manifest.registration_id +
                 "' has no implementation in this program (declared in a TreeNodesModel in " +
                 manifest.declared_at.ToString() + "); run it with talon dry-run, or register it");
      return nullptr;
    }
    switch (manifest.kind) {
      case NodeKind::kAction:
        return NodePtr(arena.Make<StubLeaf>(std::move(name), config, options_.default_action_stub));
      case NodeKind::kCondition:
        return NodePtr(
            arena.Make<StubLeaf>(std::move(name), config, options_.default_condition_stub));
      case NodeKind::kControl:
        return NodePtr(arena.Make<Sequence>(std::move(name), config));
      case NodeKind::kDecorator:
      case NodeKind::kSubTree:
        return NodePtr(arena.Make<PassThrough>(std::move(name), config));
    }
  } catch (const PortValueError& error) {
    const XmlAttribute* attribute = document.FindAttribute(element, error.port());
    SourceLocation location = document.LocationOf(element);
    if (attribute != nullptr) {
      location = error.column_in_value() > 0
                     ? document.LocationInValue(*attribute, error.column_in_value())
                     : document.LocationOf(*attribute);
    }
    Report(location,
           "port '" + error.port() + "' of " + manifest.registration_id + ": " + error.what());
  } catch (const LoadError& error) {
    for (const Diagnostic& diagnostic : error.diagnostics())
      diagnostics_.push_back(diagnostic);
  } catch (const std::exception& error) {
    Report(document.LocationOf(element),
           "cannot create " + manifest.registration_id + ": " + error.what());
  }
  return nullptr;
}

TreeNode* TreeBuilder::BuildElement(const XmlDocument& document, const XmlElement& element,
                                    const Scope& scope) {
  // Building, ticking and halting recurse once per level: a bound keeps a pathological file
  // from overflowing the stack.
  if (depth_ >= kMaxDepth) {
    Report(document.LocationOf(element),
           "nesting deeper than " + std::to_string(kMaxDepth) + " levels (SubTrees included)");
    return nullptr;
  }
  struct DepthGuard {
    int& depth;
    explicit DepthGuard(int& d) : depth(++d) {}
    ~DepthGuard() { --depth; }
  } guard(depth_);
  if (element.name == "SubTree") return BuildSubTree(document, element, scope);
  std::string_view id;
  std::optional<NodeKind> explicit_kind;
  const NodeManifest* manifest = FindType(document, element, id, explicit_kind);
  if (manifest == nullptr) {
    BuildChildren(document, element, scope, nullptr);
    return nullptr;
  }
  if (explicit_kind && *explicit_kind != manifest->kind) {
    const std::string type(id);
    Report(document.LocationOf(element),
           "'" + type + "' is a " + std::string(ToString(manifest->kind)) + ", not a " +
               std::string(ToString(*explicit_kind)) + "; write <" +
               std::string(ToString(manifest->kind)) + " ID=\"" + type + "\"> or <" + type + ">");
  }
  std::string name;
  NodeConfig& config = NewConfig(document, element, *manifest, scope, name);
  BindPorts(document, element, *manifest, config, name);
  CompileConditions(document, element, config);
  const bool children_ok = CheckChildCount(document, element, *manifest, id);
  const std::size_t errors_before = diagnostics_.size();
  // Instantiated even after earlier problems, so that `talon check` also reports what the
  // node's constructor finds (a syntax error in a Script's code).
  NodePtr node = Instantiate(document, element, *manifest, config, std::move(name));
  TreeNode* raw = node.get();
  if (node) tree_.nodes_.push_back(std::move(node));
  BuildChildren(document, element, scope, children_ok ? raw : nullptr);
  if (raw != nullptr && diagnostics_.size() == errors_before) {
    try {
      raw->Validate();
    } catch (const std::exception& error) {
      Report(document.LocationOf(element),
             std::string(id) + " '" + raw->name() + "': " + error.what());
    }
  }
  return raw;
}

void TreeBuilder::BuildChildren(const XmlDocument& document, const XmlElement& element,
                                const Scope& scope, TreeNode* parent) {
  // Node kinds follow the base classes (NodeFactory::Register), so the casts are exact.
  ControlNode* control = nullptr;
  DecoratorNode* decorator = nullptr;
  if (parent != nullptr && parent->kind() == NodeKind::kControl) {
    control = static_cast<ControlNode*>(parent);
    control->ReserveChildren(
        tree_.arena_->MakeArray<TreeNode*>(static_cast<std::size_t>(element.child_count)));
  } else if (parent != nullptr &&
             (parent->kind() == NodeKind::kDecorator || parent->kind() == NodeKind::kSubTree)) {
    decorator = static_cast<DecoratorNode*>(parent);
  }
  document.ForEachChild(element, [&](const XmlElement& child_element) {
    TreeNode* child = BuildElement(document, child_element, scope);
    if (child == nullptr) return;
    if (control != nullptr) control->AddChild(*child);
    if (decorator != nullptr) decorator->SetChild(*child);
  });
}

TreeNode* TreeBuilder::BuildSubTree(const XmlDocument& document, const XmlElement& element,
                                    const Scope& scope) {
  const XmlAttribute* id_attribute = document.FindAttribute(element, "ID");
  if (id_attribute == nullptr || id_attribute->value.empty()) {
    Report(document.LocationOf(element), "<SubTree> needs an ID attribute naming a BehaviorTree");
    return nullptr;
  }
  const std::string tree_id(id_attribute->value);
  const TreeDefinition* definition = document_.FindTree(tree_id);
  if (definition == nullptr) {
    Report(document.LocationOf(*id_attribute),
           "unknown subtree '" + tree_id + "'" + DidYouMean(tree_id, document_.tree_ids()));
    return nullptr;
  }
  if (std::find(subtree_stack_.begin(), subtree_stack_.end(), tree_id) != subtree_stack_.end()) {
    std::string cycle;
    for (const std::string& id : subtree_stack_)
      cycle += id + " -> ";
    Report(document.LocationOf(*id_attribute), "subtree cycle: " + cycle + tree_id);
    return nullptr;
  }
  if (element.child_count != 0) {
    Report(document.LocationOf(element), "<SubTree> takes no children, has " +
                                             std::to_string(element.child_count) +
                                             "; its nodes live in BehaviorTree '" + tree_id + "'");
  }
  if (subtree_manifest_ == nullptr) subtree_manifest_ = factory_.Find("SubTree");
  const NodeManifest& manifest = *subtree_manifest_;
  std::string name;
  NodeConfig& config = NewConfig(document, element, manifest, scope, name);
  if (document.FindAttribute(element, "name") == nullptr) {
    // Unnamed SubTrees are named after their tree, with the uid for uniqueness.
    name = tree_id;
    const std::string uid = std::to_string(config.uid);
    config.path = tree_.arena_->Concatenate({scope.prefix, tree_id, "::", uid});
  }
  CompileConditions(document, element, config);
  auto child_blackboard = Blackboard::Create(scope.blackboard, std::string(config.path));
  tree_.scopes_.push_back(child_blackboard);
  tree_.subtrees_.push_back(
      SubtreeInstance{std::string(config.path), tree_id, child_blackboard.get()});
  RemapSubTreePorts(document, element, tree_id, scope, *child_blackboard);
  SubTreeNode* raw = tree_.arena_->Make<SubTreeNode>(name, config);
  tree_.nodes_.push_back(NodePtr(raw));
  const XmlElement* root = SingleRootOf(*definition);
  if (root == nullptr) return raw;
  subtree_stack_.push_back(tree_id);
  TreeNode* child =
      BuildElement(*definition->document, *root,
                   Scope{child_blackboard, tree_.arena_->Concatenate({config.path, "/"})});
  subtree_stack_.pop_back();
  if (child != nullptr) raw->SetChild(*child);
  return raw;
}

void TreeBuilder::RemapSubTreePorts(const XmlDocument& document, const XmlElement& element,
                                    const std::string& tree_id, const Scope& parent,
                                    Blackboard& child) {
  const auto model_entry = document_.models().find(tree_id);
  const NodeManifest* model =
      model_entry != document_.models().end() ? &model_entry->second : nullptr;
  // Auto-remapping is switched on last: literals belong to the subtree's own scope, as in
  // BehaviorTree.CPP, whatever the order of the attributes.
  bool auto_remap = false;
  for (const XmlAttribute& attribute : document.attributes(element)) {
    const std::string_view key = attribute.name;
    if (key == "ID" || key == "name" || IsConditionAttribute(key) || IsEditorAttribute(key)) {
      continue;
    }
    if (key == "_autoremap") {
      std::string error;
      if (!detail::ParseBool(attribute.value, auto_remap, error)) {
        Report(document.LocationOf(attribute), "_autoremap: " + error);
      }
      continue;
    }
    if (key.front() == '_') {
      Report(document.LocationOf(attribute),
             "unknown attribute '" + std::string(key) + "' on SubTree" +
                 DidYouMean(std::string(key), SpecialAttributeNames()));
      continue;
    }
    const PortInfo* port = model ? model->FindPort(key) : nullptr;
    if (model != nullptr && port == nullptr) {
      std::vector<std::string> names;
      for (const PortInfo& candidate : model->ports)
        names.push_back(candidate.name);
      Report(document.LocationOf(attribute),
             "unknown port '" + std::string(key) + "' of subtree '" + tree_id + "'" +
                 DidYouMean(std::string(key), names) + " (" + PortNames(*model) + ")");
      continue;
    }
    if (IsBlackboardReference(attribute.value)) {
      const std::string_view parent_key = ReferencedKey(attribute.value, key);
      child.AddRemap(std::string(key), std::string(parent_key));
      // Created now so the parent owns the entry even before anything writes it.
      parent.blackboard->Resolve(parent_key);
      continue;
    }
    if (port != nullptr && port->type != nullptr) {
      std::string error;
      Value value = Value::Parse(*port->type, attribute.value, error);
      if (value.empty()) {
        Report(document.LocationOf(attribute), "port '" + std::string(key) + "' of subtree '" +
                                                   tree_id + "' expects " + port->type_name + ": " +
                                                   error);
        continue;
      }
      Entry& entry = child.Resolve(key);
      entry.SetValue(std::move(value));
      key_types_.GiveLiteral(entry);
    } else {
      Entry& entry = child.Resolve(key);
      entry.SetValue(InferLiteral(attribute.value));
      key_types_.GiveLiteral(entry);
    }
  }
  if (model != nullptr) AddModelDefaults(document, element, *model, child);
  child.EnableAutoRemap(auto_remap);
}

void TreeBuilder::AddModelDefaults(const XmlDocument& document, const XmlElement& element,
                                   const NodeManifest& model, Blackboard& child) {
  for (const PortInfo& port : model.ports) {
    if (!port.default_text) continue;
    // Looked up again rather than collected while remapping: no list to allocate per SubTree.
    const XmlAttribute* given = document.FindAttribute(element, port.name);
    if (given != nullptr && IsSubTreePortAttribute(port.name)) continue;
    if (IsBlackboardReference(*port.default_text)) {
      child.AddRemap(port.name, std::string(ReferencedKey(*port.default_text, port.name)));
    } else {
      std::string error;
      Value value = port.type ? Value::Parse(*port.type, *port.default_text, error) : Value();
      Entry& entry = child.Resolve(port.name);
      entry.SetValue(value.empty() ? InferLiteral(*port.default_text) : std::move(value));
      key_types_.GiveLiteral(entry);
    }
  }
}

}  // namespace talon::bt
