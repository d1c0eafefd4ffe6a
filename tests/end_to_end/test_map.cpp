// lightnav map: a mapping drive on the tracker's pose writes the grid (map_server pair + MRPT
// .gridmap), the costmap, the extracted obstacles and the atlas; the tables the route passes are
// found where they are, and `run --atlas` plans on them and relocalises in the atlas. Bad routes are
// bad input (exit 2, nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "cli_runner.h"
#include "lightnav/mapping/grid_files.h"

using namespace lightnav::testutil;

namespace {

const std::string kRoom = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";

struct Rect {
  double x, y, length, width;
};

std::vector<Rect> obstacleRows(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<Rect> out;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream f(line);
    std::string cell;
    while (std::getline(f, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() == 11 && v[7] == 0) out.push_back({v[1], v[2], v[3], v[4]});  // first circle row per obstacle
  }
  return out;
}

}  // namespace

TEST(MapCommand, ShortDriveMapsTheTablesItPasses) {
  const std::string dir = scratchDir("map_short") + "/m";
  // Up the aisle at x = -1.5, then along y = -1.5 to the west wall: the four tables at (-3|0, -3|0).
  const CliResult r = runLightnav("map " + kRoom + " --set \"mapping.route=-1.5 -4.25 -1.5 -1.5 -4.25 -1.5\" --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto m = readFlatJson(dir + "/metrics.json");
  EXPECT_EQ(m["reason"], "done");
  EXPECT_EQ(m["waypoints_reached"], "3");
  EXPECT_EQ(m["collisions"], "0");
  EXPECT_EQ(m["lost_frames"], "0");
  EXPECT_EQ(m["frames_mapped"], m["frames"]);
  EXPECT_LT(std::stod(m["ate_rmse_m"]), 0.03);
  // The grid's poses (the frames at their keyframe anchors after the full BA) are as good.
  EXPECT_LT(std::stod(m["map_ate_rmse_m"]), 0.03);
  EXPECT_EQ(m["revisit_loops"], "0");  // the pass is off by default
  for (const char* f : {"grid.pgm", "grid.yaml", "grid.gridmap", "costmap.png", "obstacles.csv", "route.csv",
                        "trajectory.csv", "map.png"})
    EXPECT_TRUE(pathExists(dir + "/" + f)) << f;
  // The map_server pair and MRPT's file hold the same grid.
  const auto a = lightnav::mapping::loadGrid(dir), b = lightnav::mapping::loadGridMap(dir + "/grid.gridmap");
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  std::size_t differ = 0;
  for (int cy = 0; cy < a.height; ++cy)
    for (int cx = 0; cx < a.width; ++cx) differ += a.state(cx, cy) != b.state(cx, cy);
  EXPECT_EQ(differ, 0u);
  // Each of the four tables next to the route: one rectangle within 10 cm (centre and size).
  const auto found = obstacleRows(readFile(dir + "/obstacles.csv"));
  for (const auto& [tx, ty] : std::vector<std::pair<double, double>>{{-3, -3}, {0, -3}, {-3, 0}, {0, 0}}) {
    double best = 1e9;
    Rect bestRect{};
    for (const Rect& f : found)
      if (std::hypot(f.x - tx, f.y - ty) < best) best = std::hypot(f.x - tx, f.y - ty), bestRect = f;
    EXPECT_LT(best, 0.10) << "table at " << tx << ", " << ty;
    EXPECT_NEAR(bestRect.length, 1.0, 0.10);
    EXPECT_NEAR(bestRect.width, 1.0, 0.10);
  }
  // run --atlas: the planners see the mapped obstacles (t1's path runs between the mapped tables).
  const CliResult run = runLightnav("run " + kRoom + " --target t1 --atlas " + dir + " --out " + dir + "-run");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(readFlatJson(dir + "-run/metrics.json")["collisions"], "0");
  // run --atlas --localization vslam --local-planner teb, the whole system: the start pose unknown, the
  // car relocalises in the atlas first, plans on the mapped obstacles, sees the tables this short
  // mapping drive did not map in its depth frames, and drives through the TEB band on the camera.
  EXPECT_TRUE(pathExists(dir + "/atlas.bin"));
  EXPECT_GT(std::stoi(m["atlas_keyframes"]), 10);
  const CliResult reloc = runLightnav("run " + kRoom + " --target t1 --atlas " + dir +
                                      " --localization vslam --local-planner teb --out " + dir + "-reloc");
  ASSERT_EQ(reloc.exit_code, 0) << reloc.err;
  auto rm = readFlatJson(dir + "-reloc/metrics.json");
  EXPECT_EQ(rm["reason"], "goal");
  EXPECT_EQ(rm["collisions"], "0");
  EXPECT_LT(std::stod(rm["reloc_error_m"]), 0.05);
  EXPECT_LT(std::stod(rm["reloc_error_deg"]), 2.0);
  EXPECT_LT(std::stod(rm["ate_rmse_m"]), 0.03);
  EXPECT_GT(std::stod(rm["min_clearance_m"]), 0.0);
  const CliResult missing = runLightnav("run " + kRoom + " --target t1 --atlas " + dir + "-none --out " + dir + "-bad");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("grid.yaml"), std::string::npos) << missing.err;
  EXPECT_FALSE(pathExists(dir + "-bad/metrics.json"));
}

TEST(MapCommand, BadRoutesAreBadInput) {
  const std::string dir = scratchDir("map_bad");
  const CliResult odd = runLightnav("map " + kRoom + " --set \"mapping.route=-1.5 -4.25 -1.5\" --out " + dir + "/a");
  EXPECT_EQ(odd.exit_code, 2);
  EXPECT_NE(odd.err.find("route"), std::string::npos) << odd.err;
  const CliResult inTable = runLightnav("map " + kRoom + " --set \"mapping.route=-3 -3\" --out " + dir + "/b");
  EXPECT_EQ(inTable.exit_code, 2);
  EXPECT_NE(inTable.err.find("inside an obstacle"), std::string::npos) << inTable.err;
  const CliResult unknown = runLightnav("map " + kRoom + " --set mapping.rout=1 --out " + dir + "/c");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_FALSE(pathExists(dir + "/a"));
  EXPECT_FALSE(pathExists(dir + "/b"));
  EXPECT_FALSE(pathExists(dir + "/c"));
}
