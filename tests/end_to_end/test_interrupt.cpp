// Interrupt safety: SIGINT (Ctrl-C) or SIGTERM during a run stops lightnav cleanly with exit 130;
// the targets already finished keep their complete folders, the one being driven leaves nothing
// (no metrics.json, no temporary files, no half-written rawlog).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include "cli_runner.h"

extern char** environ;

using namespace lightnav::testutil;
namespace fs = std::filesystem;

namespace {

// Starts lightnav with `args` (no shell), stdout/stderr to /dev/null.
pid_t startLightnav(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string bin = LIGHTNAV_BINARY;
  argv.push_back(bin.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, bin.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

bool waitFor(const std::string& path, std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (fs::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

int exitCodeOf(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);  // killed: the handler did not run
}

std::vector<std::string> temporaries(const std::string& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(e.path().string());
  return out;
}

}  // namespace

TEST(Interrupt, SigintDuringRunKeepsFinishedTargetsAndLeavesNothingPartial) {
  for (int signal : {SIGINT, SIGTERM}) {
    const std::string dir = scratchDir(signal == SIGINT ? "interrupt_int" : "interrupt_term");
    const std::string room = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";
    // Recorded runs take seconds each (rendering and compressing the frames): t0 finishes, and the
    // signal comes while t1's rawlog is being written under its temporary name.
    const pid_t pid = startLightnav({"run", room, "--target", "all", "--record", "--set", "camera.rate_hz=5", "--out", dir});
    ASSERT_GT(pid, 0);
    const std::string first = dir + "/paper_room-t0-cbf";
    ASSERT_TRUE(waitFor(first + "/metrics.json", std::chrono::seconds(600)));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (temporaries(dir + "/paper_room-t1-cbf").empty() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_FALSE(temporaries(dir + "/paper_room-t1-cbf").empty()) << "t1's recording never started";
    kill(pid, signal);
    EXPECT_EQ(exitCodeOf(pid), 130);
    for (const char* f : {"metrics.json", "trajectory.csv", "plan.csv", "trajectory.png", "timeseries.png", "report.html", "run.rawlog", "groundtruth.txt"})
      EXPECT_TRUE(fs::exists(first + "/" + f)) << f;
    EXPECT_FALSE(fs::exists(dir + "/paper_room-t1-cbf/metrics.json"));
    EXPECT_FALSE(fs::exists(dir + "/paper_room-t1-cbf/run.rawlog"));
    EXPECT_FALSE(fs::exists(dir + "/paper_room-t2-cbf"));
    EXPECT_TRUE(temporaries(dir).empty()) << temporaries(dir).front();
  }
}
