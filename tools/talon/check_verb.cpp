#include "check_verb.hpp"

#include <iostream>

#include "bt/xml/tree_loader.hpp"
#include "tools/mission/node_catalogue.hpp"
#include "verb_failed.hpp"

namespace talon::tools {
namespace {

struct CheckOptions {
  std::vector<std::string> files;
  std::vector<std::string> palettes;
};

void RunCheck(const CheckOptions& options) {
  bt::NodeFactory factory = MakeNodeFactory();
  int problems = 0;
  for (const std::string& palette : options.palettes) {
    try {
      bt::LoadPalette(palette, factory);
    } catch (const bt::LoadError& error) {
      for (const bt::Diagnostic& diagnostic : error.diagnostics()) {
        std::cerr << diagnostic.ToString() << '\n';
        ++problems;
      }
    }
  }
  bt::LoadOptions load_options;
  load_options.stub_unimplemented = true;
  const bt::TreeLoader loader(factory);
  int valid_files = 0;
  for (const std::string& file : options.files) {
    const std::vector<bt::Diagnostic> diagnostics = loader.CheckFile(file, load_options);
    for (const bt::Diagnostic& diagnostic : diagnostics)
      std::cerr << diagnostic.ToString() << '\n';
    problems += static_cast<int>(diagnostics.size());
    if (diagnostics.empty()) ++valid_files;
  }
  const int files = static_cast<int>(options.files.size());
  if (problems > 0) {
    std::cerr << "talon check: " << problems << (problems == 1 ? " problem" : " problems") << " in "
              << (files - valid_files) << " of " << files << (files == 1 ? " file" : " files")
              << '\n';
    throw VerbFailed(1);
  }
  std::cout << "talon check: " << files << (files == 1 ? " file" : " files") << " valid\n";
}

}  // namespace

void AddCheckVerb(CLI::App& app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* check = app.add_subcommand("check", "Validate tree files without running them");
  check->add_option("files", options->files, "tree XML files")->required();
  check->add_option("--palette", options->palettes,
                    "TreeNodesModel file declaring node types of other plugins");
  check->callback([options] { RunCheck(*options); });
}

}  // namespace talon::tools
