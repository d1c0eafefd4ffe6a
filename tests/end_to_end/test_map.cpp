// lightnav map: a mapping drive on the tracker's pose writes the grid (map_server pair + MRPT
// .gridmap), the costmap, the extracted obstacles and the atlas; the tables the route passes are
// found where they are, and `run --atlas` plans on them and relocalises in the atlas. Bad routes are
// bad input (exit 2, nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include "cli_runner.h"
#include "sanitizers.h"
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

// The extracted rectangles' sides are whole grid cells held as float (1.1 m reads back as
// 1.10000014): a bound of whole cells is met with this much to spare.
constexpr double kFloatSlack = 1e-6;

// The rectangle of `found` nearest the 1 x 1 m table at (tx, ty): within `centre` of it, its sides
// within `size` of 1 m.
void expectTableMapped(const std::vector<Rect>& found, double tx, double ty, double centre, double size) {
  double best = 1e9;
  Rect nearest{};
  for (const Rect& f : found)
    if (std::hypot(f.x - tx, f.y - ty) < best) best = std::hypot(f.x - tx, f.y - ty), nearest = f;
  EXPECT_LE(best, centre) << "table at " << tx << ", " << ty;
  EXPECT_NEAR(nearest.length, 1.0, size + kFloatSlack) << "table at " << tx << ", " << ty;
  EXPECT_NEAR(nearest.width, 1.0, size + kFloatSlack) << "table at " << tx << ", " << ty;
}

// Runs `lightnav map` on the paper room with `args` into `dir`: the metrics of a drive that drove
// its route (no collision, at most `maxLostFrames` frames lost) and ended with `reason` (done: exit 0; incomplete, the map
// below [mapping] min_coverage: exit 3), empty (and a failure recorded) otherwise.
std::map<std::string, std::string> completedMapDrive(const std::string& args, const std::string& dir,
                                                     const std::string& reason = "done", int maxLostFrames = 0) {
  const CliResult r = runLightnav("map " + kRoom + args + " --out " + dir);
  EXPECT_EQ(r.exit_code, reason == "done" ? 0 : 3) << r.err;
  if (r.exit_code != (reason == "done" ? 0 : 3)) return {};
  auto m = readFlatJson(dir + "/metrics.json");
  EXPECT_EQ(m["reason"], reason);
  EXPECT_EQ(m["collisions"], "0");
  EXPECT_LE(std::stoi(m["lost_frames"]), maxLostFrames);
  return m;
}

}  // namespace

TEST(MapCommand, ShortDriveMapsTheTablesItPasses) {
  const std::string dir = scratchDir("map_short") + "/m";
  // Up the aisle at x = -1.5, then along y = -1.5 to the west wall: the four tables at (-3|0, -3|0).
  // A quarter of the room: the map is incomplete (exit 3), its files written all the same.
  auto m = completedMapDrive(" --set \"mapping.route=-1.5 -4.25 -1.5 -1.5 -4.25 -1.5\"", dir, "incomplete");
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m["waypoints_reached"], "3");
  EXPECT_GT(std::stod(m["coverage"]), 0.2);
  EXPECT_LT(std::stod(m["coverage"]), 0.95);
  // A scan is kept each time the car moved 3 cm or turned 3 degrees (moving about 1.2 cm a frame):
  // far fewer than the frames, at least one per 5 cm of path.
  const int mapped = std::stoi(m["frames_mapped"]);
  EXPECT_LT(mapped, std::stoi(m["frames"]) / 2);
  EXPECT_GE(mapped, int(std::stod(m["path_length_m"]) / 0.05));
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
  for (const auto& [tx, ty] : std::vector<std::pair<double, double>>{{-3, -3}, {0, -3}, {-3, 0}, {0, 0}})
    expectTableMapped(found, tx, ty, 0.10, 0.10);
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

// Exploring the paper room (the default strategy): the car knows nothing of the room but its walls,
// plans only on what its camera mapped so far, and ends when no frontier is worth a drive. The map:
// all nine tables, each within 5 cm (centre) and 10 cm (size) of the truth, the occupied cells' IoU
// with the true footprints at least 0.9, complete (coverage >= 0.95). Without the visits to the
// places far from the track (explore_visit_distance = 0): they add half again to the drive (855
// against 568 s simulated, 12 minutes of CI's wall clock) and change nothing this test asserts; they
// are tested by Explorer.VisitsTheReachablePlacesFarFromWhereItDroveUntilNoneIsLeft and driven by
// the pocket-room tests, and the default drive's figures are in docs/RESULTS.md.
TEST(MapCommand, ExploringMapsTheWholeRoomWithinTheBounds) {
  LIGHTNAV_SKIP_UNDER_ASAN("the whole-room drive takes about 4 minutes in Release");
  const std::string dir = scratchDir("map_default") + "/m";
  // The 16,000-frame drive may lose single frames in its fastest turns (frame-to-frame matches
  // falling to about 30), each tracked again at the next frame: at most one in a thousand.
  auto m = completedMapDrive(" --set mapping.explore_visit_distance=0", dir, "done", 16);
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m["strategy"], "explore");
  EXPECT_EQ(m["exploration_end"], "no_frontier");
  EXPECT_EQ(m["obstacles_found"], "9");
  EXPECT_GE(std::stod(m["occupied_iou"]), 0.9);
  EXPECT_GE(std::stod(m["coverage"]), 0.95);  // a complete map (exit 0)
  EXPECT_LE(std::stod(m["max_centre_error_m"]), 0.05);
  EXPECT_LE(std::stod(m["max_size_error_m"]), 0.10 + kFloatSlack);  // two 5 cm cells
  EXPECT_LT(std::stod(m["map_ate_rmse_m"]), 0.03);
  EXPECT_TRUE(pathExists(dir + "/goals.csv"));
  EXPECT_TRUE(pathExists(dir + "/loops.csv"));
  EXPECT_FALSE(pathExists(dir + "/route.csv"));
  // The same from the obstacles file: one rectangle per table, where the table is.
  const std::vector<Rect> found = obstacleRows(readFile(dir + "/obstacles.csv"));
  EXPECT_EQ(found.size(), 9u);
  for (double tx : {-3.0, 0.0, 3.0})
    for (double ty : {-3.0, 0.0, 3.0}) expectTableMapped(found, tx, ty, 0.05, 0.10);
}

// A room with a corner fenced off (tests/data/scenarios/pocket_room.ini): the pocket's floor is
// never seen and no path leads there; exploring ends by itself (no frontier worth a drive) long
// before its time budget, with the reachable floor mapped.
TEST(MapCommand, ExploringEndsInARoomWithAnUnreachablePocket) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "a 200 s exploring drive; the Release suite runs it";
#endif
  const std::string dir = scratchDir("map_pocket") + "/m";
  const CliResult r = runLightnav("map " + std::string(LIGHTNAV_SOURCE_DIR) + "/tests/data/scenarios/pocket_room.ini --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto m = readFlatJson(dir + "/metrics.json");
  EXPECT_EQ(m["reason"], "done");
  EXPECT_EQ(m["exploration_end"], "no_frontier");
  EXPECT_EQ(m["collisions"], "0");
  EXPECT_LT(std::stod(m["sim_time_s"]), 600.0);
  EXPECT_GE(std::stod(m["coverage"]), 0.95);
  EXPECT_LT(std::stod(m["map_ate_rmse_m"]), 0.03);
}

// A drive that cannot map the room in its time budget is no success: exit 3, reason incomplete,
// the files written all the same.
TEST(MapCommand, AMapThatCannotBeCompletedExitsThree) {
  const std::string dir = scratchDir("map_budget") + "/m";
  const CliResult r = runLightnav("map " + kRoom + " --set mapping.explore_time=15 --out " + dir);
  ASSERT_EQ(r.exit_code, 3) << r.err;
  auto m = readFlatJson(dir + "/metrics.json");
  EXPECT_EQ(m["reason"], "incomplete");
  EXPECT_EQ(m["exploration_end"], "time_budget");
  EXPECT_LT(std::stod(m["coverage"]), 0.95);
  EXPECT_TRUE(pathExists(dir + "/grid.pgm"));
  EXPECT_TRUE(pathExists(dir + "/atlas.bin"));
  // Exploring takes no route: a route with strategy explore is bad input.
  const CliResult bad = runLightnav("map " + kRoom + " --set mapping.strategy=explore --set \"mapping.route=-1.5 -4.25\" --out " + dir + "-bad");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("strategy"), std::string::npos) << bad.err;
  EXPECT_FALSE(pathExists(dir + "-bad"));
}
