#pragma once
// Every stepfis command: a name, a one-line summary, and its entry point.
// Each command lives in its own cmd_<name>.cpp and is listed in commands.cpp.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace stepfis::cli {

using CommandFn = int (*)(const std::vector<std::string>& args);

struct Command {
  std::string_view name;
  std::string_view summary;
  CommandFn run;
};

std::span<const Command> commands();

}  // namespace stepfis::cli

namespace stepfis::cli {
int cmdVersion(const std::vector<std::string>& args);
int cmdEval(const std::vector<std::string>& args);
int cmdSurface(const std::vector<std::string>& args);
int cmdConvert(const std::vector<std::string>& args);
int cmdSimulate(const std::vector<std::string>& args);
int cmdProfile(const std::vector<std::string>& args);
int cmdInspect(const std::vector<std::string>& args);
int cmdTune(const std::vector<std::string>& args);
int cmdReport(const std::vector<std::string>& args);
int cmdExportC(const std::vector<std::string>& args);
int cmdSteps(const std::vector<std::string>& args);
int cmdCalibrate(const std::vector<std::string>& args);
int cmdPdr(const std::vector<std::string>& args);
int cmdImport(const std::vector<std::string>& args);
int cmdEvaluate(const std::vector<std::string>& args);
}
