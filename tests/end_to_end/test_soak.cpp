// scripts/soak.sh on three generated rooms: every run accounted for in soak.csv, the checks pass
// (no crash, NaN or collision) and the summary counts them; bad arguments are refused.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <sys/wait.h>

#include "cli_runner.h"

using namespace lightnav::testutil;

namespace {

int runSoak(const std::string& args, const std::string& out) {
  const std::string cmd = "LIGHTNAV=" + std::string(LIGHTNAV_BINARY) + " SOAK_OUT=" + out + " bash " +
                          std::string(LIGHTNAV_SOURCE_DIR) + "/scripts/soak.sh " + args + " > " + out + ".log 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(Soak, ThreeTruthRoomsAreAllAccountedFor) {
  const std::string out = scratchDir("soak") + "/s";
  ASSERT_EQ(runSoak("truth 3", out), 0) << readFile(out + ".log");
  std::istringstream csv(readFile(out + "/soak.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "room,exit,reason,collisions,numbers,wall_s");
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_NE(line.find(",0,finite,"), std::string::npos) << line;  // 0 collisions, every number finite
    EXPECT_TRUE(line.find(",0,goal,") != std::string::npos || line.find(",3,") != std::string::npos) << line;
  }
  EXPECT_EQ(rows, 3);
  const std::string summary = readFile(out + "/summary.txt");
  EXPECT_NE(summary.find("soak: 3 rooms"), std::string::npos) << summary;
  EXPECT_NE(summary.find("crashes (signal) 0"), std::string::npos) << summary;
}

TEST(Soak, BadArgumentsAreRefused) {
  const std::string dir = scratchDir("soak_bad");
  EXPECT_EQ(runSoak("sideways 3", dir + "/a"), 2);
  EXPECT_EQ(runSoak("truth 0", dir + "/b"), 2);
  EXPECT_EQ(runSoak("truth 3 rrt", dir + "/c"), 2);
}
