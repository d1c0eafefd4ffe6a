#pragma once
// The subcommands of `lightnav`. Each takes its arguments after the subcommand name and returns the
// process exit code (0 success, 3 run finished without reaching the goal); bad input throws Error.
#include <string>
#include <vector>

namespace lightnav::cli {

int runCommand(const std::vector<std::string>& args);
int planCommand(const std::vector<std::string>& args);
int benchCommand(const std::vector<std::string>& args);
int benchMergeCommand(const std::vector<std::string>& args);
int generateCommand(const std::vector<std::string>& args);
int exportTumCommand(const std::vector<std::string>& args);
int importTumCommand(const std::vector<std::string>& args);
int trackCommand(const std::vector<std::string>& args);
int mapCommand(const std::vector<std::string>& args);

}  // namespace lightnav::cli
