// The `talon` command users type. It runs the light verbs (check, dry-run, nodes, view) itself,
// linked with none of OpenCV, so that it starts in milliseconds (an editor runs `talon check`
// on every save), and hands every other command line, --help and --version included, to
// libexec/talon-heavy, which has every verb and pays some 0.2 s to load its shared libraries.
// tools/README.md, "What links where", says which libraries go where.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <string_view>

#include "check_verb.hpp"
#include "dry_run_verb.hpp"
#include "heavy_talon.hpp"
#include "nodes_verb.hpp"
#include "talon_app.hpp"
#include "view_verb.hpp"

namespace {

struct LightVerb {
  std::string_view name;
  void (*add)(CLI::App&) = nullptr;
};

constexpr std::array kLightVerbs{
    LightVerb{"check", talon::tools::AddCheckVerb},
    LightVerb{"dry-run", talon::tools::AddDryRunVerb},
    LightVerb{"nodes", talon::tools::AddNodesVerb},
    LightVerb{"view", talon::tools::AddViewVerb},
};

// The verb CLI11 will take: talon's own options (--help, --version) are flags without values,
// so it is the first argument that does not start with '-' ("talon --help run" shows run's
// help), unless a "--" comes first, after which CLI11 takes no verb.
std::string_view ChosenVerb(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view argument = argv[i];
    if (argument == "--") return {};
    if (!argument.starts_with('-')) return argument;
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view verb = ChosenVerb(argc, argv);
  const auto* light = std::ranges::find(kLightVerbs, verb, &LightVerb::name);
  if (light == kLightVerbs.end()) return talon::tools::ExecHeavyTalon(argv);
  // Only the chosen verb: a light verb's errors never list the others, and talon-heavy, which
  // has them all, answers every command line that needs them (a missing or mistyped verb).
  CLI::App app;
  talon::tools::ConfigureTalonApp(app);
  light->add(app);
  return talon::tools::RunTalonApp(app, argc, argv);
}
