// Faults in the loop ([faults], docs/scenario-format.md) on the paper room with the camera tracker:
// each fault ends the run at the goal or with a clean `lost`, never with a collision; after a kidnap
// the tracker reports the loss and, with an atlas, relocalises and the car reaches the goal where it
// truly is. Targets are near and runs short: these runs are repeated under the sanitizers.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "cli_runner.h"

using namespace lightnav::testutil;

namespace {

const std::string kRoom = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";
// 1.3 m from the start (-4, -4), south of the table at (-3, -3).
const std::string kNear = " --set \"target.near.pose=-2.8 -4.2\" --target near";

struct FaultRun {
  std::string dir;
  CliResult cli;
  std::map<std::string, std::string> metrics;
  std::vector<std::vector<double>> trajectory;  // trajectory.csv rows
};

FaultRun runWithFaults(const std::string& name, const std::string& args) {
  const std::string dir = scratchDir("faults_" + name);
  FaultRun r;
  r.dir = dir;
  r.cli = runLightnav("run " + kRoom + " --localization vslam --local-planner none " + args + " --out " + dir);
  if (!pathExists(dir + "/metrics.json")) return r;
  r.metrics = readFlatJson(dir + "/metrics.json");
  std::istringstream in(readFile(dir + "/trajectory.csv"));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream f(line);
    std::string cell;
    while (std::getline(f, cell, ',')) row.push_back(std::stod(cell));
    r.trajectory.push_back(row);
  }
  return r;
}

// The run ended at the goal (exit 0) or lost (exit 3), with no contact.
void expectGoalOrCleanLost(const FaultRun& r) {
  ASSERT_TRUE(r.cli.exit_code == 0 || r.cli.exit_code == 3) << r.cli.err;
  const std::string reason = r.metrics.at("reason");
  EXPECT_TRUE(reason == "goal" || reason == "lost") << reason;
  EXPECT_EQ(r.cli.exit_code == 0, reason == "goal");
  EXPECT_EQ(r.metrics.at("collisions"), "0");
  EXPECT_GT(std::stod(r.metrics.at("min_clearance_m")), 0.0);
}

// True distance (m) of the car's last position to (x, y).
double finalDistanceTo(const FaultRun& r, double x, double y) {
  const auto& last = r.trajectory.back();
  return std::hypot(last[1] - x, last[2] - y);
}

}  // namespace

TEST(Faults, FramesLostForAWhileStopTheCarWhichThenGoesOn) {
  const FaultRun r = runWithFaults("drop_window", kNear + " --set \"faults.drop_window=1 2\"");
  expectGoalOrCleanLost(r);
  EXPECT_EQ(r.metrics.at("reason"), "goal");
  EXPECT_EQ(r.metrics.at("dropped_frames"), "30");  // 1 s at 30 Hz
  // No frame for more than 0.25 s: the pose is invalid and the car stands still until frames come.
  bool stoodStill = false;
  for (const auto& row : r.trajectory)
    if (row[0] > 1.4 && row[0] < 1.9) stoodStill = stoodStill || (row[4] == 0 && row[5] == 0);
  EXPECT_TRUE(stoodStill);
  EXPECT_LT(finalDistanceTo(r, -2.8, -4.2), 0.15);
}

TEST(Faults, FramesLostForGoodEndTheRunAsLost) {
  const FaultRun r = runWithFaults("drop_forever", kNear + " --set \"faults.drop_window=1 1000\"");
  expectGoalOrCleanLost(r);
  EXPECT_EQ(r.cli.exit_code, 3);
  EXPECT_EQ(r.metrics.at("reason"), "lost");
  // The last frame's estimate in use 0.05 s after it ([run] tracking_latency), the pose invalid 0.1 s
  // after that (three camera periods), the run ends max_lost_time (3 s) later.
  EXPECT_NEAR(std::stod(r.metrics.at("sim_time_s")), 1.0 + 0.05 + 0.1 + 3.0, 0.1);
}

TEST(Faults, RandomlyDroppedFrames) {
  const FaultRun r = runWithFaults("drop_random", kNear + " --set faults.drop_probability=0.3");
  expectGoalOrCleanLost(r);
  const double dropped = std::stod(r.metrics.at("dropped_frames"));
  const double frames = dropped + std::stod(r.metrics.at("tracked_frames")) + std::stod(r.metrics.at("lost_frames"));
  EXPECT_NEAR(dropped, 0.3 * frames, 4 * std::sqrt(frames * 0.3 * 0.7));  // binomial, 4 sigma
  // The same seed, the same drops and the same drive, byte for byte.
  const FaultRun again = runWithFaults("drop_random_again", kNear + " --set faults.drop_probability=0.3");
  EXPECT_EQ(readFile(again.dir + "/trajectory.csv"), readFile(r.dir + "/trajectory.csv"));
  EXPECT_EQ(again.metrics.at("dropped_frames"), r.metrics.at("dropped_frames"));
}

TEST(Faults, DepthHolesMotionBlurAndALightingChange) {
  for (const auto& [name, faults] : std::vector<std::pair<std::string, std::string>>{
           {"holes", "--set faults.depth_hole_fraction=0.3 --set faults.depth_holes_from=1"},
           {"blur", "--set faults.blur_length_px=15 --set \"faults.blur_window=1 3\""},
           {"light", "--set faults.light_gain=0.6 --set faults.light_offset=-20 --set faults.light_from=1"}}) {
    SCOPED_TRACE(name);
    const FaultRun r = runWithFaults(name, kNear + " " + faults);
    expectGoalOrCleanLost(r);
    EXPECT_EQ(r.metrics.at("dropped_frames"), "0");
    if (r.metrics.at("reason") == "goal") {
      EXPECT_LT(finalDistanceTo(r, -2.8, -4.2), 0.15);
    }
  }
}

TEST(Faults, KidnapWithoutAnAtlasEndsAsLostNotInATable) {
  // Moved 1.5 m at 2 s: the tracker loses the view, and a new map from its last pose would be a guess.
  const FaultRun r = runWithFaults("kidnap_no_atlas", " --set \"target.near.pose=-1.5 -2.8\" --target near"
                                                 " --set faults.kidnap_time=2 --set \"faults.kidnap_pose=-1.5 -3.9 90\"");
  expectGoalOrCleanLost(r);
  EXPECT_EQ(r.metrics.at("reason"), "lost");
  EXPECT_EQ(r.metrics.at("kidnapped"), "true");
  EXPECT_EQ(r.metrics.at("lost_episodes"), "1");
}

TEST(Faults, KidnapWithAnAtlasIsNoticedAndRelocalised) {
  const std::string map = scratchDir("faults_map") + "/m";
  // Up the aisle at x = -1.5: the atlas sees the start and the aisle heading north.
  const CliResult m = runLightnav("map " + kRoom + " --set \"mapping.route=-1.5 -4.25 -1.5 -2.5\" --set mapping.min_coverage=0 --out " + map);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  // At 2 s the car is moved into the aisle facing north-east, 45 deg off every view the atlas has:
  // it stands still, then turns in place until it finds itself, and drives on to the target.
  const FaultRun r = runWithFaults("kidnap_atlas", "--atlas " + map + " --set \"target.near.pose=-1.5 -2.8\" --target near"
                                              " --set faults.kidnap_time=2 --set \"faults.kidnap_pose=-1.5 -3.9 45\"");
  expectGoalOrCleanLost(r);
  EXPECT_EQ(r.metrics.at("reason"), "goal");
  EXPECT_EQ(r.metrics.at("kidnapped"), "true");
  EXPECT_EQ(r.metrics.at("lost_episodes"), "1");
  EXPECT_EQ(r.metrics.at("relocalizations"), "2");  // at the start and after the kidnap
  EXPECT_GT(std::stoi(r.metrics.at("search_cycles")), 0);
  EXPECT_GT(std::stod(r.metrics.at("longest_loss_s")), 1.0);
  // Where it truly ended: at the target (its goal tolerance 0.1 m, plus the tracker's error).
  EXPECT_LT(finalDistanceTo(r, -1.5, -2.8), 0.15);
  // While lost the car never moved forward.
  for (const auto& row : r.trajectory) {
    if (row[0] > 2.3 && row[0] < 2.0 + std::stod(r.metrics.at("longest_loss_s"))) {
      EXPECT_EQ(row[4], 0.0) << row[0];
    }
  }
}

TEST(Faults, BadFaultValuesAreBadInput) {
  const std::string dir = scratchDir("faults_bad");
  const CliResult r = runLightnav("run " + kRoom + " --set faults.drop_probability=2 --out " + dir + "/o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("[faults] drop_probability"), std::string::npos) << r.err;
  const CliResult k = runLightnav("run " + kRoom + " --set faults.kidnap_time=1 --set \"faults.kidnap_pose=-3 -3 0\" --out " + dir + "/k");
  EXPECT_EQ(k.exit_code, 2);
  EXPECT_NE(k.err.find("[faults] kidnap_pose"), std::string::npos) << k.err;
  EXPECT_FALSE(pathExists(dir + "/o/metrics.json"));
}
