#include "nodes_verb.hpp"

#include <fstream>
#include <iostream>

#include "bt/xml/palette_writer.hpp"
#include "tools/mission/node_catalogue.hpp"
#include "verb_failed.hpp"

namespace talon::tools {
namespace {

struct NodesOptions {
  std::vector<std::string> types;
  std::string palette_path;
  bool include_builtins = false;
};

std::string_view DirectionWord(bt::PortDirection direction) {
  switch (direction) {
    case bt::PortDirection::kInput:
      return "in";
    case bt::PortDirection::kOutput:
      return "out";
    case bt::PortDirection::kInOut:
      return "inout";
  }
  return "in";
}

void PrintManifest(const bt::NodeManifest& manifest) {
  std::cout << manifest.registration_id << " (" << bt::ToString(manifest.kind) << ")\n";
  if (!manifest.description.empty()) std::cout << "    " << manifest.description << '\n';
  for (const bt::PortInfo& port : manifest.ports) {
    std::cout << "    " << DirectionWord(port.direction) << ' ' << port.name << ": "
              << (port.type_name.empty() ? "any" : port.type_name);
    if (port.default_text) std::cout << " = \"" << *port.default_text << '"';
    if (port.required()) std::cout << " (required)";
    if (!port.constraint.empty()) std::cout << " [" << port.constraint.ToString() << ']';
    if (!port.description.empty()) std::cout << " - " << port.description;
    std::cout << '\n';
  }
}

void RunNodes(const NodesOptions& options) {
  const bt::NodeFactory factory = MakeNodeFactory();
  if (!options.palette_path.empty()) {
    std::ofstream out(options.palette_path);
    out << bt::WritePalette(factory, options.include_builtins);
    if (!out) {
      std::cerr << "talon nodes: cannot write '" << options.palette_path << "'\n";
      throw VerbFailed(1);
    }
    std::cout << "talon nodes: palette written to " << options.palette_path << '\n';
    return;
  }
  if (options.types.empty()) {
    for (const bt::NodeManifest* manifest : factory.Manifests())
      PrintManifest(*manifest);
    return;
  }
  for (const std::string& type : options.types) {
    const bt::NodeManifest* manifest = factory.Find(type);
    if (manifest == nullptr) {
      std::cerr << "talon nodes: unknown node type '" << type << "'"
                << bt::DidYouMean(type, factory.RegistrationIds()) << '\n';
      throw VerbFailed(1);
    }
    PrintManifest(*manifest);
  }
}

}  // namespace

void AddNodesVerb(CLI::App& app) {
  auto options = std::make_shared<NodesOptions>();
  CLI::App* nodes = app.add_subcommand("nodes", "List node types and their ports");
  nodes->add_option("types", options->types, "node types to describe (default: all)");
  nodes->add_option("--palette", options->palette_path,
                    "write a TreeNodesModel palette for Groot2 to this file");
  nodes->add_flag("--include-builtins", options->include_builtins,
                  "include the engine's built-in nodes in the palette");
  nodes->callback([options] { RunNodes(*options); });
}

}  // namespace talon::tools
