// lightnav run --localization vslam: the controller drives on the camera tracker's pose. The paper
// room's t1 run reaches the goal without a collision, its metrics carry the tracker's ATE and the
// trajectory the estimated pose beside the true one; with --record, `track --rawlog` tracks the same
// frames as well (from an unknown start: its own first-camera frame, so its poses are not
// bit-identical to the run's).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "cli_runner.h"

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

  // The recorded frames through `lightnav track`: every frame tracked, the same accuracy class.
  const CliResult t = runLightnav("track --rawlog " + dir + "/run/run.rawlog --out " + dir + "/track");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  auto tm = readFlatJson(dir + "/track/metrics.json");
  EXPECT_EQ(tm["lost_frames"], "0");
  EXPECT_EQ(tm["frames"], m["tracked_frames"]);
  EXPECT_LT(std::stod(tm["ate_rmse_m"]), 0.02);
}

TEST(VslamRun, UnknownLocalizationIsABadInput) {
  const std::string dir = scratchDir("vslam_bad");
  const std::string room = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";
  const CliResult r = runLightnav("run " + room + " --target t1 --set run.localization=gps --local-planner none --out " + dir + "/o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("localization"), std::string::npos) << r.err;
  EXPECT_FALSE(pathExists(dir + "/o/metrics.json"));
}
