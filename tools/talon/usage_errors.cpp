#include "tools/talon/usage_errors.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "bt/core/errors.hpp"

namespace talon::tools {
namespace {

constexpr int kBadUsageExitCode = 2;

// Fails a value that reads as a number but not a finite one ("inf", "nan", "1e999"); leaves
// anything else to CLI11's own conversion and its message.
std::string FiniteOrNotANumber(std::string& value) {
  char* end = nullptr;
  const double number = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0' || std::isfinite(number)) return {};
  return "'" + value + "' is not a finite number";
}

// CLI11 names an option's type "FLOAT" for float, double and their vectors and optionals,
// followed by ":" and its validators' descriptions when it has some.
bool IsFloatingPoint(const CLI::Option& option) {
  const std::string type = option.get_type_name();
  return type.rfind("FLOAT", 0) == 0 && (type.size() == 5 || type[5] == ':');
}

// "talon dry-run": the verbs CLI11 had reached when it failed.
std::string VerbPath(const CLI::App& app, const std::string& command) {
  std::string path = command;
  const CLI::App* current = &app;
  while (!current->get_subcommands().empty()) {
    current = current->get_subcommands().front();
    path += " " + current->get_name();
  }
  return path;
}

// For a command line without a verb CLI11 says only "A subcommand is required", even when the
// user typed one wrong: name what was typed, the verbs there are and the nearest of them.
std::string MissingVerbMessage(const CLI::App& app) {
  std::vector<std::string> verbs;
  std::string list;
  for (const CLI::App* verb : app.get_subcommands([](const CLI::App*) { return true; })) {
    verbs.push_back(verb->get_name());
    list += (list.empty() ? "" : ", ") + verb->get_name();
  }
  const std::vector<std::string> typed = app.remaining();
  if (typed.empty()) return "expected a verb: " + list;
  const std::string& first = typed.front();
  if (first.starts_with("-")) return "unknown option '" + first + "'; expected a verb: " + list;
  return "'" + first + "' is not a verb (the verbs are " + list + ")" +
         bt::DidYouMean(first, verbs);
}

}  // namespace

void RequireFiniteNumbers(CLI::App& app) {
  // No description, so that --help keeps showing FLOAT rather than FLOAT:FINITE everywhere.
  CLI::Validator finite(FiniteOrNotANumber, "", "finite");
  finite.non_modifying();
  for (CLI::Option* option : app.get_options()) {
    // Added in front (CLI11's transform does that; this one changes nothing), so it runs
    // before a verb's own range check, whose message for inf would print DBL_MAX in full.
    if (IsFloatingPoint(*option)) option->transform(finite);
  }
  for (CLI::App* verb : app.get_subcommands([](CLI::App*) { return true; })) {
    RequireFiniteNumbers(*verb);
  }
}

CLI::Validator NotNegative() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        char* end = nullptr;
        const double number = std::strtod(value.c_str(), &end);
        if (end == value.c_str() || *end != '\0' || !(number < 0.0)) return {};
        return "'" + value + "' is negative; expected 0 or more";
      },
      "NONNEGATIVE", "not negative");
}

int ExitOnUsageError(const CLI::App& app, const CLI::ParseError& error,
                     const std::string& command) {
  if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
    return app.exit(error);  // --help, --version
  }
  const std::string verb = VerbPath(app, command);
  const bool no_verb = verb == command &&
                       error.get_exit_code() == static_cast<int>(CLI::ExitCodes::RequiredError) &&
                       std::string_view(error.what()).find("subcommand") != std::string_view::npos;
  std::string message = no_verb ? MissingVerbMessage(app) : error.what();
  for (char& c : message) {
    if (c == '\n') c = ' ';
  }
  std::cerr << verb << ": " << message << " (" << verb << " --help)\n";
  return kBadUsageExitCode;
}

}  // namespace talon::tools
