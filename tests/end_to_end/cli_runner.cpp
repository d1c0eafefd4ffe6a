#include "cli_runner.h"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace lightnav::testutil {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool pathExists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

std::string scratchDir(const std::string& name) {
  const std::string dir = "/tmp/lightnav_test_" + std::to_string(::getpid()) + "_" + name;
  std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
  return dir;
}

CliResult runLightnav(const std::string& args) {
  static int counter = 0;
  const std::string base = "/tmp/lightnav_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::string cmd = std::string(LIGHTNAV_BINARY) + " " + args + " >" + base + ".out 2>" + base + ".err </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(base + ".out");
  r.err = readFile(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

std::map<std::string, std::string> readFlatJson(const std::string& path) {
  std::map<std::string, std::string> m;
  const std::regex line(R"re(^\s*"([^"]+)":\s*"?([^",]*)"?,?\s*$)re");
  std::istringstream in(readFile(path));
  std::string l;
  std::smatch sm;
  while (std::getline(in, l))
    if (std::regex_match(l, sm, line)) m[sm[1]] = sm[2];
  return m;
}

}  // namespace lightnav::testutil
