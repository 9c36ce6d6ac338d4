// stepfis: the headless command line of the workbench.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "io/json_fields.h"

namespace {

void printUsage() {
  std::printf("usage: stepfis COMMAND [ARGS...]   (stepfis COMMAND --help for details)\n\ncommands:\n");
  for (const auto& c : stepfis::cli::commands())
    std::printf("  %-12.*s %.*s\n", static_cast<int>(c.name.size()), c.name.data(), static_cast<int>(c.summary.size()),
                c.summary.data());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" || std::string(argv[1]) == "help") {
    printUsage();
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  if (name == "--version") return stepfis::cli::cmdVersion({});
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& c : stepfis::cli::commands()) {
    if (c.name != name) continue;
    try {
      return c.run(args);
    } catch (const stepfis::cli::UsageError& e) {
      std::fprintf(stderr, "stepfis %s: %s\n", name.c_str(), e.what());
      return 2;
    } catch (const nlohmann::json::exception& e) {
      // Every reader rephrases its JSON errors; what gets here is a printout: say what failed, not the library's code.
      if (e.id == 316)
        std::fprintf(stderr, "stepfis %s: error: cannot print the JSON output: a text in it is not valid UTF-8\n", name.c_str());
      else
        std::fprintf(stderr, "stepfis %s: error: %s\n", name.c_str(), stepfis::io::jsonErrorText(e).c_str());
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "stepfis %s: error: %s\n", name.c_str(), e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "stepfis: unknown command '%s' (see stepfis --help)\n", name.c_str());
  return 2;
}
