// lightnav run --local-planner teb: the car follows the global reference through the TEB band.
// The paper room reaches its targets; two boxes the map does not hold, across the reference, stop a
// run without a local planner (a collision) but not the TEB run, which sees them in the depth frames
// and goes around (re-planning the global reference around them); a box shuttling across the
// reference, into which a run without a local planner drives, is passed with room to spare.
#include <gtest/gtest.h>

#include "cli_runner.h"

using namespace lightnav::testutil;

namespace {

std::string scenario(const std::string& name) { return std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/" + name; }

std::map<std::string, std::string> run(const std::string& args, const std::string& dir, int expected_exit) {
  const CliResult r = runLightnav("run " + args + " --out " + dir);
  EXPECT_EQ(r.exit_code, expected_exit) << r.err;
  return readFlatJson(dir + "/metrics.json");
}

}  // namespace

TEST(TebRun, PaperRoomT1ReachesTheGoal) {
  const std::string dir = scratchDir("teb_run");
  auto m = run(scenario("paper_room.ini") + " --target t1 --local-planner teb", dir + "/t1", 0);
  EXPECT_EQ(m["local_planner"], "teb");
  EXPECT_EQ(m["reason"], "goal");
  EXPECT_EQ(m["collisions"], "0");
  EXPECT_GT(std::stod(m["min_clearance_m"]), 0.0);
}

TEST(TebRun, GoesAroundBoxesTheMapDoesNotHold) {
  const std::string dir = scratchDir("teb_unmapped");
  // Without a local planner the global reference runs into the boxes.
  auto none = run(scenario("paper_room_unmapped.ini") + " --target t1 --local-planner none", dir + "/none", 3);
  EXPECT_EQ(none["reason"], "collision");
  auto teb = run(scenario("paper_room_unmapped.ini") + " --target t1", dir + "/teb", 0);
  EXPECT_EQ(teb["reason"], "goal");
  EXPECT_EQ(teb["collisions"], "0");
  EXPECT_GT(std::stod(teb["min_clearance_m"]), 0.0);
}

// The last line of safety: with the obstacle layer blinded (it keeps no point beyond 0.1 m) the band
// follows the reference into the first box; the depth stop check alone, on the raw depth in the car's
// frame, halts the car short of it (the run ends in a deadlock, not a contact); without it they collide.
TEST(TebRun, TheDepthStopCheckHaltsTheCarBeforeABoxTheBandDoesNotSee) {
  const std::string dir = scratchDir("teb_stop_check");
  const std::string blind = scenario("paper_room_unmapped.ini") + " --target t1 --set local_layer.range=0.1";
  auto off = run(blind + " --set stop_check.enabled=false", dir + "/off", 3);
  EXPECT_EQ(off["reason"], "collision");
  EXPECT_EQ(off["stop_check_cycles"], "0");
  auto on = run(blind, dir + "/on", 3);
  EXPECT_EQ(on["reason"], "deadlock");
  EXPECT_EQ(on["collisions"], "0");
  EXPECT_GT(std::stod(on["min_clearance_m"]), 0.02);  // measured 0.047 m (standoff 0.05 m)
  EXPECT_GT(std::stoi(on["stop_check_cycles"]), 0);
}

// Two generated rooms whose cars start facing a wall with their goals behind them. Room 3 (0.95 m
// from the wall): before the band kept clear of the walls, it ran into the corner, where the depth
// stop check held the car until the run ended in a deadlock. Room 81 (1.16 m): the first band must
// turn the car round and Ipopt did not finish it in its 100 iterations; every cycle began again
// from the same pose and failed the same way. Without a band the car now turns in place toward the
// reference.
TEST(TebRun, ACarStartedFacingAWallTurnsOutOfTheCorner) {
  const std::string dir = scratchDir("teb_corner");
  ASSERT_EQ(runLightnav("generate --random 82 --seed 31000 --out " + dir + "/rooms").exit_code, 0);
  for (const char* room : {"random_31000_3", "random_31000_81"}) {
    auto m = run(dir + "/rooms/" + room + ".ini --local-planner teb", dir + "/" + room, 0);
    EXPECT_EQ(m["reason"], "goal") << room;
    EXPECT_EQ(m["collisions"], "0") << room;
    EXPECT_GT(std::stod(m["min_clearance_m"]), 0.05) << room;
  }
}

TEST(TebRun, PassesAShuttlingBox) {
  const std::string dir = scratchDir("teb_moving");
  // The box crosses the reference as the car comes: without a local planner they collide.
  auto none = run(scenario("paper_room_moving.ini") + " --target t1 --local-planner none", dir + "/none", 3);
  EXPECT_EQ(none["reason"], "collision");
  auto m = run(scenario("paper_room_moving.ini") + " --target t1", dir + "/teb", 0);
  EXPECT_EQ(m["reason"], "goal");
  EXPECT_EQ(m["collisions"], "0");
  EXPECT_GT(std::stod(m["min_clearance_m"]), 0.1);  // measured 0.31 m
}
