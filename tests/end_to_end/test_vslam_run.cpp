// lightnav run --localization vslam: the controller drives on the camera tracker's pose. The paper
// room's t1 run reaches the goal without a collision, its metrics carry the tracker's ATE and the
// trajectory the estimated pose beside the true one; with --record, `track --rawlog --known-start`
// reproduces the run's tracker trajectory exactly (tracker.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "cli_runner.h"
#include "sanitizers.h"

using namespace lightnav::testutil;

namespace {

std::vector<std::vector<double>> csvRows(const std::string& text, std::string* header) {
  std::istringstream in(text);
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream f(line);
    std::string cell;
    while (std::getline(f, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST(VslamRun, PaperRoomT1ReachesTheGoalOnTheTrackersPose) {
  LIGHTNAV_SKIP_UNDER_ASAN("the tracked drive of MapCommand.ShortDriveMapsTheTablesItPasses covers it");
  const std::string dir = scratchDir("vslam_run");
  const std::string room = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";
  const CliResult r = runLightnav("run " + room + " --target t1 --localization vslam --local-planner none --record --out " +
                                  dir + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto m = readFlatJson(dir + "/run/metrics.json");
  EXPECT_EQ(m["localization"], "vslam");
  EXPECT_EQ(m["reason"], "goal");
  EXPECT_EQ(m["collisions"], "0");
  EXPECT_EQ(m["lost_frames"], "0");
  const double ate = std::stod(m["ate_rmse_m"]);
  EXPECT_GT(ate, 0.0);   // an estimate, not the truth
  EXPECT_LT(ate, 0.02);  // measured 0.69 cm (docs/tracker.md)
  EXPECT_GT(std::stod(m["min_clearance_m"]), 0.0);

  // trajectory.csv: the estimate the controller saw, close to the truth all along.
  std::string header;
  const auto rows = csvRows(readFile(dir + "/run/trajectory.csv"), &header);
  EXPECT_EQ(header, "t,x,y,theta,v,omega,min_h,clearance,est_x,est_y,est_theta");
  ASSERT_GT(rows.size(), 200u);
  double worst = 0, differs = 0;
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 11u);
    const double e = std::hypot(row[1] - row[8], row[2] - row[9]);
    worst = std::max(worst, e);
    differs += e > 1e-6;
  }
  EXPECT_LT(worst, 0.15);
  EXPECT_GT(differs, rows.size() / 2);  // the controller did not see the truth
  EXPECT_NEAR(std::stod(m["max_pose_error_m"]), worst, 1e-6);

  // The recording replayed through `lightnav track --known-start` (the tracker starts where the
  // run's did): the run's tracker trajectory, to the last printed digit of every pose.
  const CliResult t = runLightnav("track --rawlog " + dir + "/run/run.rawlog --known-start --out " + dir + "/track");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  auto tm = readFlatJson(dir + "/track/metrics.json");
  EXPECT_EQ(tm["lost_frames"], "0");
  EXPECT_EQ(tm["frames"], m["tracked_frames"]);
  // (the ground truth differs in the last bits: MRPT's CPose3D does not round-trip yaw exactly)
  EXPECT_NEAR(std::stod(tm["ate_rmse_m"]), std::stod(m["ate_rmse_m"]), 1e-6);
  const auto body = [](const std::string& text) { return text.substr(text.find('\n') + 1); };  // past the header
  const std::string runPoses = body(readFile(dir + "/run/tracker.txt"));
  EXPECT_GT(std::count(runPoses.begin(), runPoses.end(), '\n'), 200);
  EXPECT_EQ(body(readFile(dir + "/track/trajectory.txt")), runPoses);
  // Without --known-start the replay starts at the origin: the same motion, other numbers.
  const CliResult o = runLightnav("track --rawlog " + dir + "/run/run.rawlog --out " + dir + "/track_origin");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(body(readFile(dir + "/track_origin/trajectory.txt")), runPoses);
  EXPECT_LT(std::stod(readFlatJson(dir + "/track_origin/metrics.json")["ate_rmse_m"]), 0.02);
}

TEST(VslamRun, UnknownLocalizationIsABadInput) {
  const std::string dir = scratchDir("vslam_bad");
  const std::string room = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";
  const CliResult r = runLightnav("run " + room + " --target t1 --set run.localization=gps --local-planner none --out " + dir + "/o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("localization"), std::string::npos) << r.err;
  EXPECT_FALSE(pathExists(dir + "/o/metrics.json"));
}
