#pragma once
// Runs the lightnav program as a user would, capturing exit code, stdout and stderr.
#include <map>
#include <string>

namespace lightnav::testutil {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

// `args` is appended to the binary path as shell words (quote them yourself if needed).
CliResult runLightnav(const std::string& args);

std::string readFile(const std::string& path);
bool pathExists(const std::string& path);
std::string scratchDir(const std::string& name);  // a fresh, empty folder for one test

// The flat metrics.json as key -> literal text (numbers, true/false, quoted strings unquoted).
std::map<std::string, std::string> readFlatJson(const std::string& path);

}  // namespace lightnav::testutil
