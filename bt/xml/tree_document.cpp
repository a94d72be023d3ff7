#include "bt/xml/tree_document.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>

#include "bt/xml/palette_writer.hpp"

namespace talon::bt {
namespace {

const std::vector<std::string> kRootChildren = {"BehaviorTree", "include", "TreeNodesModel"};
const std::vector<std::string> kModelKinds = {"Action", "Condition", "Control", "Decorator",
                                              "SubTree"};
const std::vector<std::string> kPortElements = {"input_port", "output_port", "inout_port"};

std::string Attribute(const XmlDocument& document, const XmlElement& element,
                      std::string_view name) {
  const XmlAttribute* attribute = document.FindAttribute(element, name);
  return attribute ? std::string(attribute->value) : std::string();
}

// `constraint_speed_m_s="&gt; 0"` from a palette's MetadataFields, put on its port.
void ReadConstraint(const XmlDocument& document, const XmlAttribute& attribute,
                    NodeManifest& manifest, std::vector<Diagnostic>& problems) {
  const std::string port_name(attribute.name.substr(kConstraintMetadataPrefix.size()));
  PortInfo* port = nullptr;
  for (PortInfo& candidate : manifest.ports) {
    if (candidate.name == port_name) port = &candidate;
  }
  if (port == nullptr) {
    problems.push_back(
        {document.LocationOf(attribute),
         "constraint for unknown port '" + port_name + "' of '" + manifest.registration_id + "'"});
    return;
  }
  std::string error;
  if (!PortConstraint::Parse(attribute.value, port->constraint, error)) {
    problems.push_back(
        {document.LocationOf(attribute),
         "constraint of port '" + port_name + "' of '" + manifest.registration_id + "': " + error});
    return;
  }
  if (std::string problem = DefaultViolation(*port); !problem.empty()) {
    problems.push_back(
        {document.LocationOf(attribute),
         "port '" + port_name + "' of '" + manifest.registration_id + "': " + problem});
    port->constraint = PortConstraint{};
  }
}

}  // namespace

std::string ReadTextFile(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status)) {
    throw LoadError(SourceLocation{path, 0, 0}, "is a directory, expected an XML file");
  }
  // A device or FIFO (/dev/zero, /dev/urandom, a pipe) may never end.
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw LoadError(SourceLocation{path, 0, 0},
                    "is not a regular file (a device, FIFO or socket), expected an XML file");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw LoadError(SourceLocation{path, 0, 0}, "cannot open the file");
  // Read in pieces rather than by the size the file reports (files under /proc say 0).
  std::string text;
  std::array<char, 1 << 16> piece{};
  while (file.read(piece.data(), piece.size()) || file.gcount() > 0) {
    text.append(piece.data(), static_cast<std::size_t>(file.gcount()));
    if (text.size() > kMaxTreeFileBytes) {
      throw LoadError(SourceLocation{path, 0, 0}, "is larger than " +
                                                      std::to_string(kMaxTreeFileBytes >> 20) +
                                                      " MiB, the most a tree file may be");
    }
  }
  return text;
}

const TypeInfo* TypeFromModelName(std::string_view name) {
  if (name == "int" || name == "int32_t") return &TypeOf<int>();
  if (name == "int64" || name == "int64_t" || name == "long") return &TypeOf<std::int64_t>();
  if (name == "unsigned" || name == "unsigned int" || name == "uint32_t") {
    return &TypeOf<unsigned>();
  }
  if (name == "double") return &TypeOf<double>();
  if (name == "float") return &TypeOf<float>();
  if (name == "bool") return &TypeOf<bool>();
  if (name == "std::string" || name == "string" ||
      name ==
          "std::__cxx11::basic_string<char, "
          "std::char_traits<char>, "
          "std::allocator<char> >") {
    return &TypeOf<std::string>();
  }
  return nullptr;
}

TreeDocument TreeDocument::FromFile(const std::string& path, const NodeFactory& factory) {
  TreeDocument document;
  std::vector<std::string> include_stack;
  document.AddFile(ReadTextFile(path), path, factory, include_stack);
  return document;
}

TreeDocument TreeDocument::FromText(std::string text, std::string file_name,
                                    const NodeFactory& factory) {
  TreeDocument document;
  std::vector<std::string> include_stack;
  document.AddFile(std::move(text), std::move(file_name), factory, include_stack);
  return document;
}

void TreeDocument::AddFile(std::string text, std::string file_name, const NodeFactory& factory,
                           std::vector<std::string>& include_stack) {
  documents_.push_back(XmlDocument::Parse(std::move(text), std::move(file_name)));
  const XmlDocument& document = documents_.back();
  const XmlElement& root = document.root();
  if (root.name != "root") {
    throw LoadError(document.LocationOf(root), "the root element is <" + std::string(root.name) +
                                                   ">, expected <root BTCPP_format=\"4\">");
  }
  const XmlAttribute* format = document.FindAttribute(root, "BTCPP_format");
  if (format == nullptr) {
    throw LoadError(document.LocationOf(root),
                    "<root> has no BTCPP_format attribute; expected BTCPP_format=\"4\"");
  }
  if (format->value != "4") {
    throw LoadError(document.LocationOf(*format),
                    "BTCPP_format=\"" + std::string(format->value) +
                        "\" is not supported; this engine reads version 4 (BTCPP_format=\"4\")");
  }
  const bool is_main_file = documents_.size() == 1;
  if (const XmlAttribute* main = document.FindAttribute(root, "main_tree_to_execute")) {
    if (is_main_file) {
      main_tree_to_execute_ = std::string(main->value);
      main_tree_offset_ = main->name_offset;
    }
  }
  std::vector<Diagnostic> problems;
  document.ForEachChild(root, [&](const XmlElement& child) {
    if (child.name == "BehaviorTree") {
      const XmlAttribute* id = document.FindAttribute(child, "ID");
      if (id == nullptr || id->value.empty()) {
        problems.push_back({document.LocationOf(child), "<BehaviorTree> needs an ID attribute"});
        return;
      }
      const std::string tree_id(id->value);
      if (const TreeDefinition* existing = FindTree(tree_id)) {
        problems.push_back({document.LocationOf(*id),
                            "tree ID '" + tree_id + "' is defined twice (first at " +
                                existing->document->LocationOf(*existing->element).ToString() +
                                ")"});
        return;
      }
      if (const NodeManifest* type = factory.Find(tree_id); type != nullptr) {
        problems.push_back({document.LocationOf(*id),
                            "tree ID '" + tree_id + "' is also the name of a node type (" +
                                std::string(ToString(type->kind)) + "); rename the tree so <" +
                                tree_id + "> is not ambiguous"});
        return;
      }
      trees_.emplace(tree_id, TreeDefinition{tree_id, &document, &child});
      tree_ids_.push_back(tree_id);
    } else if (child.name == "include") {
      const XmlAttribute* path = document.FindAttribute(child, "path");
      if (path == nullptr || path->value.empty()) {
        problems.push_back({document.LocationOf(child), "<include> needs a path attribute"});
        return;
      }
      if (document.FindAttribute(child, "ros_pkg") != nullptr) {
        problems.push_back({document.LocationOf(child),
                            "<include ros_pkg=...> is not supported; give a path relative to "
                            "this file"});
        return;
      }
      std::filesystem::path target(std::string(path->value));
      if (target.is_relative()) {
        target = std::filesystem::path(document.file()).parent_path() / target;
      }
      const std::string target_name = target.lexically_normal().string();
      include_stack.push_back(document.file());
      if (std::find(include_stack.begin(), include_stack.end(), target_name) !=
          include_stack.end()) {
        problems.push_back(
            {document.LocationOf(*path), "include cycle: '" + target_name + "' includes itself"});
        include_stack.pop_back();
        return;
      }
      std::string text;
      try {
        text = ReadTextFile(target_name);
      } catch (const LoadError& error) {
        problems.push_back(
            {document.LocationOf(*path), "cannot read included file '" + target_name +
                                             "': " + error.diagnostics().front().message});
        include_stack.pop_back();
        return;
      }
      AddFile(std::move(text), target_name, factory, include_stack);
      include_stack.pop_back();
    } else if (child.name == "TreeNodesModel") {
      ReadModel(document, child, factory);
    } else {
      problems.push_back({document.LocationOf(child),
                          "unexpected element <" + std::string(child.name) +
                              "> in <root>; expected BehaviorTree, include or TreeNodesModel" +
                              DidYouMean(std::string(child.name), kRootChildren)});
    }
  });
  if (!problems.empty()) throw LoadError(std::move(problems));
}

void TreeDocument::ReadModel(const XmlDocument& document, const XmlElement& model,
                             const NodeFactory& factory) {
  std::vector<Diagnostic> problems;
  document.ForEachChild(model, [&](const XmlElement& entry) {
    const std::optional<NodeKind> kind = ParseNodeKind(entry.name);
    if (!kind) {
      problems.push_back({document.LocationOf(entry),
                          "unexpected <" + std::string(entry.name) +
                              "> in TreeNodesModel; expected Action, Condition, Control, "
                              "Decorator or SubTree" +
                              DidYouMean(std::string(entry.name), kModelKinds)});
      return;
    }
    const std::string id = Attribute(document, entry, "ID");
    if (id.empty()) {
      problems.push_back({document.LocationOf(entry),
                          "<" + std::string(entry.name) + "> in TreeNodesModel needs an ID"});
      return;
    }
    NodeManifest manifest;
    manifest.registration_id = id;
    manifest.kind = *kind;
    // The file only: a line number would cost a scan of the file on every load.
    manifest.declared_at = SourceLocation{document.file(), 0, 0};
    manifest.description = std::string(entry.text);
    SetDefaultChildCounts(manifest);
    std::vector<const XmlAttribute*> constraints;
    document.ForEachChild(entry, [&](const XmlElement& port_element) {
      PortInfo port;
      if (port_element.name == "input_port") {
        port.direction = PortDirection::kInput;
      } else if (port_element.name == "output_port") {
        port.direction = PortDirection::kOutput;
      } else if (port_element.name == "inout_port") {
        port.direction = PortDirection::kInOut;
      } else if (port_element.name == "MetadataFields") {
        // Read once the ports are known: a palette may list its metadata first.
        document.ForEachChild(port_element, [&](const XmlElement& field) {
          for (const XmlAttribute& attribute : document.attributes(field)) {
            if (attribute.name.starts_with(kConstraintMetadataPrefix)) {
              constraints.push_back(&attribute);
            }
          }
        });
        return;
      } else if (port_element.name == "description") {
        manifest.description = std::string(port_element.text);
        return;
      } else {
        problems.push_back({document.LocationOf(port_element),
                            "unexpected <" + std::string(port_element.name) + "> in model of '" +
                                id + "'; expected input_port, output_port or inout_port" +
                                DidYouMean(std::string(port_element.name), kPortElements)});
        return;
      }
      port.name = Attribute(document, port_element, "name");
      if (port.name.empty()) {
        problems.push_back(
            {document.LocationOf(port_element), "a port of '" + id + "' needs a name attribute"});
        return;
      }
      port.type_name = Attribute(document, port_element, "type");
      port.type = TypeFromModelName(port.type_name);
      if (const XmlAttribute* value = document.FindAttribute(port_element, "default")) {
        port.default_text = std::string(value->value);
      }
      port.description = std::string(port_element.text);
      // A model cannot say "required", and BehaviorTree.CPP does not require model ports.
      port.optional = true;
      manifest.ports.push_back(std::move(port));
    });
    for (const XmlAttribute* attribute : constraints) {
      ReadConstraint(document, *attribute, manifest, problems);
    }
    // A model of a type this program implements adds nothing (palettes list built-ins too).
    if (factory.Find(id) == nullptr || *kind == NodeKind::kSubTree) {
      models_.insert_or_assign(id, std::move(manifest));
    }
  });
  if (!problems.empty()) throw LoadError(std::move(problems));
}

const TreeDefinition* TreeDocument::FindTree(std::string_view id) const {
  const auto found = trees_.find(id);
  return found == trees_.end() ? nullptr : &found->second;
}

const TreeDefinition& TreeDocument::MainTree(const std::string& preferred) const {
  const XmlDocument& main = documents_.front();
  if (!preferred.empty()) {
    if (const TreeDefinition* tree = FindTree(preferred)) return *tree;
    throw LoadError(SourceLocation{main.file(), 0, 0}, "no BehaviorTree with ID '" + preferred +
                                                           "'" + DidYouMean(preferred, tree_ids_));
  }
  if (!main_tree_to_execute_.empty()) {
    if (const TreeDefinition* tree = FindTree(main_tree_to_execute_)) return *tree;
    throw LoadError(main.LocationOf(main_tree_offset_),
                    "main_tree_to_execute names '" + main_tree_to_execute_ +
                        "', but there is no BehaviorTree with that ID" +
                        DidYouMean(main_tree_to_execute_, tree_ids_));
  }
  if (tree_ids_.empty()) {
    throw LoadError(main.LocationOf(main.root()), "the file defines no <BehaviorTree>");
  }
  if (tree_ids_.size() > 1) {
    std::string names;
    for (const std::string& id : tree_ids_)
      names += (names.empty() ? "" : ", ") + id;
    throw LoadError(main.LocationOf(main.root()),
                    "several trees (" + names +
                        ") and no main tree; add main_tree_to_execute=\"...\" to <root>");
  }
  return *FindTree(tree_ids_.front());
}

}  // namespace talon::bt
