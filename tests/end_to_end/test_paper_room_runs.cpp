// The paper's planning study end to end through the CLI: every target reached with no collision,
// h_i > 0, positive clearance and time to collision throughout, a path within 10% of the exact shortest path around the
// SRP circles, and byte-identical outputs for the same scenario and seed.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cli_runner.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/planning/shortest_path.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;
using namespace lightnav::testutil;

namespace {
const std::string kRoom = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";

// (x, y) columns 2 and 3 of a trajectory.csv / plan.csv.
std::vector<Vec2> positions(const std::string& csv) {
  std::vector<Vec2> pts;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string t, x, y;
    std::getline(f, t, ',');
    std::getline(f, x, ',');
    std::getline(f, y, ',');
    pts.push_back({std::stod(x), std::stod(y)});
  }
  return pts;
}

// metrics.json without the wall-clock fields, which legitimately differ between runs.
std::string withoutTimings(const std::string& json) {
  std::istringstream in(json);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("plan_time_ms") == std::string::npos && line.find("wall_time_s") == std::string::npos &&
        line.find("real_time_factor") == std::string::npos)
      out += line + "\n";
  return out;
}
}  // namespace

TEST(PaperRoom, AllFourTargetsWithTrueLocalisation) {
  const world::Scenario s = world::loadScenario(kRoom);
  const std::string dir = scratchDir("paper");
  for (const char* t : {"t0", "t1", "t2", "t3"}) {
    const std::string out = dir + "/" + t;
    const CliResult r = runLightnav("run " + kRoom + " --target " + t +
                                    " --planner cbf --localization truth --local-planner none --out " + out);
    ASSERT_EQ(r.exit_code, 0) << t << "\n" << r.err;
    auto m = readFlatJson(out + "/metrics.json");
    EXPECT_EQ(m["goal_reached"], "true") << t;
    EXPECT_EQ(m["reason"], "goal") << t;
    EXPECT_EQ(m["collisions"], "0") << t;
    EXPECT_EQ(m["collisions_while_moving"], "0") << t;
    ASSERT_TRUE(m.count("min_time_to_collision_s")) << t;
    EXPECT_GT(std::stod(m["min_time_to_collision_s"]), 0.0) << t;  // never touching, always something ahead
    EXPECT_GT(std::stod(m["min_h"]), 0.0) << t;
    EXPECT_GT(std::stod(m["min_clearance_m"]), 0.0) << t;
    const auto problem = planning::problemFromScenario(s, *s.findTarget(t));
    const double shortest = planning::shortestSrpPath(problem).length;
    EXPECT_LE(std::stod(m["path_length_m"]), 1.10 * shortest) << t << ": shortest " << shortest;
    for (const char* f : {"trajectory.csv", "plan.csv", "trajectory.png"}) EXPECT_TRUE(pathExists(out + "/" + f)) << f;
    EXPECT_EQ(readFile(out + "/trajectory.csv").rfind("t,x,y,theta,v,omega,min_h,clearance\n", 0), 0u);
    EXPECT_EQ(readFile(out + "/trajectory.png").substr(1, 3), "PNG");
    // The car, driven by the same QP at its true state, follows the global plan closely.
    const auto plan = positions(readFile(out + "/plan.csv")), driven = positions(readFile(out + "/trajectory.csv"));
    double worst = 0;
    for (const auto& p : driven) {
      double d = INFINITY;
      for (const auto& q : plan) d = std::min(d, (p - q).norm());
      worst = std::max(worst, d);
    }
    EXPECT_LT(worst, 0.05) << t;
  }
}

TEST(PaperRoom, SameSeedSameBytes) {
  const std::string dir = scratchDir("determinism");
  for (const char* sub : {"a", "b"})
    ASSERT_EQ(runLightnav("run " + kRoom + " --target t2 --seed 5 --out " + dir + "/" + sub).exit_code, 0);
  EXPECT_EQ(readFile(dir + "/a/trajectory.csv"), readFile(dir + "/b/trajectory.csv"));
  EXPECT_EQ(readFile(dir + "/a/plan.csv"), readFile(dir + "/b/plan.csv"));
  const std::string a = withoutTimings(readFile(dir + "/a/metrics.json"));
  EXPECT_EQ(a, withoutTimings(readFile(dir + "/b/metrics.json")));
  EXPECT_NE(a.find("\"seed\": 5"), std::string::npos);
}

TEST(PaperRoom, PlanSubcommandWritesThePlanOnly) {
  const std::string dir = scratchDir("plan") + "/p";
  const CliResult r = runLightnav("plan " + kRoom + " --target t3 --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto m = readFlatJson(dir + "/plan.json");
  EXPECT_EQ(m["status"], "goal");
  EXPECT_GT(std::stod(m["min_h"]), 0.0);
  EXPECT_TRUE(pathExists(dir + "/plan.png"));
  EXPECT_FALSE(pathExists(dir + "/trajectory.csv"));
}

TEST(PaperRoom, UnreachableTargetExitsThree) {
  // The paper's literal CLF-CBF-QP deadlocks in front of the first table: exit 3, reason deadlock.
  const std::string dir = scratchDir("deadlock") + "/d";
  const CliResult r = runLightnav("run " + kRoom + " --target t1 --set planner.cbf.barrier_point=center "
                                  "--set planner.cbf.heading_reference=fixed --out " + dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  auto m = readFlatJson(dir + "/metrics.json");
  EXPECT_EQ(m["reason"], "deadlock");
  EXPECT_EQ(m["goal_reached"], "false");
  EXPECT_EQ(m["time_to_goal_s"], "null");
}
