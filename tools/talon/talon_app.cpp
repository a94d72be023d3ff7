#include "tools/talon/talon_app.hpp"

#include <iostream>
#include <string>

#include "bt/core/errors.hpp"
#include "tools/talon/usage_errors.hpp"
#include "tools/talon/verb_failed.hpp"

namespace talon::tools {

void ConfigureTalonApp(CLI::App& app) {
  app.description("talon: behaviour-tree missions for UAV interception");
  app.set_version_flag("--version", std::string("talon ") + TALON_VERSION);
  app.require_subcommand(1);
}

int RunTalonApp(CLI::App& app, int argc, char** argv) {
  RequireFiniteNumbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return ExitOnUsageError(app, error, "talon");
  } catch (const VerbFailed& failed) {
    return failed.code;
  } catch (const bt::LoadError& error) {
    for (const auto& diagnostic : error.diagnostics())
      std::cerr << diagnostic.ToString() << '\n';
    return 1;
  } catch (const std::exception& error) {
    std::cerr << "talon: error: " << error.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace talon::tools
