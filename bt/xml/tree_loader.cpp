#include "bt/xml/tree_loader.hpp"

#include <unordered_set>

#include "bt/xml/tree_builder.hpp"
#include "bt/xml/tree_document.hpp"

namespace talon::bt {

Tree TreeLoader::LoadFile(const std::string& path, const LoadOptions& options) const {
  const TreeDocument document = TreeDocument::FromFile(path, factory_);
  return TreeBuilder(factory_, document, options).Build(document.MainTree(options.main_tree_id));
}

Tree TreeLoader::LoadText(std::string xml, const LoadOptions& options,
                          std::string file_name) const {
  const TreeDocument document =
      TreeDocument::FromText(std::move(xml), std::move(file_name), factory_);
  return TreeBuilder(factory_, document, options).Build(document.MainTree(options.main_tree_id));
}

std::vector<Diagnostic> TreeLoader::CheckFile(const std::string& path,
                                              const LoadOptions& options) const {
  std::vector<Diagnostic> problems;
  // A subtree used by several trees would otherwise report its problems once per user. A set,
  // not a search of the list: a tree with 20,000 bad attributes has as many problems.
  std::unordered_set<std::string> seen;
  try {
    const TreeDocument document = TreeDocument::FromFile(path, factory_);
    // The main tree is resolved as for a run, so that check fails whatever run would fail
    // on: a main tree named but missing, or several trees and none named (which tree would
    // run?). A file that defines no tree at all is left alone (a TreeNodesModel to include).
    if (!document.tree_ids().empty() || document.names_main_tree() ||
        !options.main_tree_id.empty()) {
      try {
        document.MainTree(options.main_tree_id);
      } catch (const LoadError& error) {
        problems = error.diagnostics();
        for (const Diagnostic& diagnostic : problems)
          seen.insert(diagnostic.ToString());
      }
    }
    for (const std::string& id : document.tree_ids()) {
      LoadOptions tree_options = options;
      tree_options.main_tree_id = id;
      for (Diagnostic& diagnostic :
           TreeBuilder(factory_, document, tree_options).Check(*document.FindTree(id))) {
        if (seen.insert(diagnostic.ToString()).second) problems.push_back(std::move(diagnostic));
      }
    }
  } catch (const LoadError& error) {
    problems.insert(problems.end(), error.diagnostics().begin(), error.diagnostics().end());
  }
  return problems;
}

void LoadPalette(const std::string& path, NodeFactory& factory) {
  const TreeDocument document = TreeDocument::FromFile(path, factory);
  for (const auto& [id, manifest] : document.models()) {
    if (manifest.kind != NodeKind::kSubTree) factory.RegisterManifest(manifest);
  }
}

}  // namespace talon::bt
