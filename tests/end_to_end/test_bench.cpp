// lightnav bench / bench-merge / generate through the CLI: the study's files, sharding that merges
// back into the unsharded rows, and generated rooms reproducible from their files.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "cli_runner.h"
#include "sanitizers.h"

using namespace lightnav::testutil;

namespace {
const std::string kRoom = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

// The comma-separated fields of a bench.csv line (the tests' rooms have no quoted names).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream in(line);
  for (std::string c; std::getline(in, c, ',');) f.push_back(c);
  return f;
}

// A bench.csv line's fields by column name, from the header line.
std::map<std::string, std::string> named(const std::string& header, const std::string& line) {
  const std::vector<std::string> names = fields(header), values = fields(line);
  EXPECT_EQ(values.size(), names.size()) << line;
  std::map<std::string, std::string> out;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) out[names[i]] = values[i];
  return out;
}

// bench.csv rows without the last column (plan_time_ms: wall clock).
std::vector<std::string> rowsWithoutTiming(const std::string& csv) {
  std::vector<std::string> out;
  for (const auto& l : lines(csv)) out.push_back(l.substr(0, l.rfind(',')));
  return out;
}
}  // namespace

TEST(Bench, PaperRoomStudyWritesItsFiles) {
  const std::string dir = scratchDir("bench") + "/b";
  const CliResult r = runLightnav("bench " + kRoom + " --planners cbf --targets all --repeat 2 --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto csv = lines(readFile(dir + "/bench.csv"));
  ASSERT_EQ(csv.size(), 1u + 4 * 2);
  EXPECT_EQ(csv[0].rfind("job,scenario,target,planner,repeat,goal_reached,reason,collisions,collisions_while_moving,", 0), 0u);
  EXPECT_NE(csv[0].find(",shortest_path_m,start,"), std::string::npos) << csv[0];
  EXPECT_EQ(csv[0].substr(csv[0].rfind(',')), ",plan_time_ms") << csv[0];
  for (std::size_t i = 1; i < csv.size(); ++i) {
    EXPECT_NE(csv[i].find(",cbf,"), std::string::npos);
    // The exact shortest path is a lower bound of the path driven (up to the goal tolerance), and the
    // planner's path is near it.
    auto f = named(csv[0], csv[i]);
    EXPECT_EQ(f["start"], "scenario");  // the start: the scenario's own
    EXPECT_EQ(f["ate_m"], "nan");       // no tracker: no ATE
    const double path = std::stod(f["path_length_m"]), shortest = std::stod(f["shortest_path_m"]);
    EXPECT_GE(path, shortest - 0.1) << csv[i];
    EXPECT_LE(path, 1.1 * shortest) << csv[i];
  }
  const std::string md = readFile(dir + "/bench.md");
  for (const char* t : {"| paper_room | t0 | cbf | 2/2 | 0 | 0 |", "| paper_room | t3 | cbf | 2/2 | 0 | 0 |", "| cbf | 8/8 | 0 | 0 |"})
    EXPECT_NE(md.find(t), std::string::npos) << t << "\n" << md;
  EXPECT_EQ(readFile(dir + "/compare.png").substr(1, 3), "PNG");
}

TEST(Bench, ShardsMergeIntoTheUnshardedRows) {
  const std::string dir = scratchDir("shards");
  const std::string common = " --random 6 --seed 3 --planners cbf";
  ASSERT_EQ(runLightnav("bench" + common + " --out " + dir + "/all").exit_code, 0);
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(runLightnav("bench" + common + " --shard " + std::to_string(i) + "/3 --out " + dir + "/s" + std::to_string(i)).exit_code, 0);
  const CliResult m = runLightnav("bench-merge " + dir + "/s0 " + dir + "/s1 " + dir + "/s2 --out " + dir + "/merged");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  const auto all = rowsWithoutTiming(readFile(dir + "/all/bench.csv"));
  EXPECT_EQ(all.size(), 7u);
  EXPECT_EQ(rowsWithoutTiming(readFile(dir + "/merged/bench.csv")), all);
  // A shard given twice is refused, as is a damaged file.
  EXPECT_EQ(runLightnav("bench-merge " + dir + "/s0 " + dir + "/s0 --out " + dir + "/dup").exit_code, 2);
  EXPECT_EQ(runLightnav("bench --random 2 --shard 3/3 --out " + dir + "/bad").exit_code, 2);
  EXPECT_FALSE(pathExists(dir + "/dup"));
  EXPECT_FALSE(pathExists(dir + "/bad"));
}

TEST(Bench, GeneratedRoomRunsTheSameFromItsFile) {
  const std::string dir = scratchDir("generate");
  ASSERT_EQ(runLightnav("generate --random 2 --seed 9 --out " + dir + "/rooms").exit_code, 0);
  ASSERT_EQ(runLightnav("bench --random 2 --seed 9 --planners cbf --out " + dir + "/b").exit_code, 0);
  // The bench wrote the same files it ran.
  EXPECT_EQ(readFile(dir + "/rooms/random_9_1.ini"), readFile(dir + "/b/scenarios/random_9_1.ini"));
  const CliResult r = runLightnav("run " + dir + "/rooms/random_9_1.ini --out " + dir + "/run");
  ASSERT_NE(r.exit_code, 2) << r.err;
  auto m = readFlatJson(dir + "/run/metrics.json");
  const auto rows = lines(readFile(dir + "/b/bench.csv"));
  ASSERT_EQ(rows.size(), 3u);
  // Row of room 1: path_length_m is column 11.
  const std::vector<std::string> f = fields(rows[2]);
  EXPECT_EQ(f[1], "random_9_1");
  EXPECT_NEAR(std::stod(f[10]), std::stod(m["path_length_m"]), 1e-6);
}

// --sweep: one job per value (every combination of two sweeps), each scenario named after its values
// and run as `run --set` would run it; a bad value is bad input before anything runs or is written.
TEST(Bench, ASweepRunsEveryCombinationAsASetWould) {
  const std::string dir = scratchDir("sweep");
  const CliResult r = runLightnav("bench " + kRoom + " --planners cbf --targets t1 --sweep car.v_max=0.3,0.5 --sweep scenario.seed=1,2 --out " +
                                  dir + "/b");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = lines(readFile(dir + "/b/bench.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_NE(rows[1].find(",paper_room@car.v_max=0.3@scenario.seed=1,t1,"), std::string::npos) << rows[1];
  EXPECT_NE(rows[4].find(",paper_room@car.v_max=0.5@scenario.seed=2,t1,"), std::string::npos) << rows[4];
  const CliResult one = runLightnav("run " + kRoom + " --target t1 --set car.v_max=0.3 --out " + dir + "/run");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const std::vector<std::string> f = fields(rows[1]);
  EXPECT_NEAR(std::stod(f[10]), std::stod(readFlatJson(dir + "/run/metrics.json")["path_length_m"]), 1e-6);
  // The slower car takes longer to the goal.
  const std::vector<std::string> g = fields(rows[3]);
  EXPECT_GT(std::stod(f[9]), std::stod(g[9]));
  for (const char* bad : {"--sweep car.v_max=0.3,-1", "--sweep car.v_max=", "--sweep nodot=1"}) {
    const CliResult e = runLightnav("bench " + kRoom + " --planners cbf --targets t1 " + bad + " --out " + dir + "/bad");
    EXPECT_EQ(e.exit_code, 2) << bad;
    EXPECT_EQ(std::count(e.err.begin(), e.err.end(), '\n'), 1) << e.err;
    EXPECT_FALSE(pathExists(dir + "/bad"));
  }
}

// --starts K: each target also from K free poses drawn from the scenario's seed; the exact shortest
// path of such a row is from its drawn start (a lower bound of the path driven from there), and the
// same seed draws the same starts.
TEST(Bench, DrawnStartsAreDrivenAndMeasuredFromThere) {
  const std::string dir = scratchDir("bench_starts");
  const std::string common = "bench " + kRoom + " --planners cbf --targets t1 --starts 2";
  ASSERT_EQ(runLightnav(common + " --out " + dir + "/a").exit_code, 0);
  ASSERT_EQ(runLightnav(common + " --out " + dir + "/b").exit_code, 0);
  const auto rows = lines(readFile(dir + "/a/bench.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rowsWithoutTiming(readFile(dir + "/b/bench.csv")), rowsWithoutTiming(readFile(dir + "/a/bench.csv")));
  std::vector<double> shortest;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    auto f = named(rows[0], rows[i]);
    EXPECT_EQ(f["start"], i == 1 ? std::string("scenario") : "drawn" + std::to_string(i - 1));
    EXPECT_EQ(f["goal_reached"], "true") << rows[i];
    EXPECT_GE(std::stod(f["path_length_m"]), std::stod(f["shortest_path_m"]) - 0.1) << rows[i];
    shortest.push_back(std::stod(f["shortest_path_m"]));
  }
  EXPECT_NE(shortest[0], shortest[1]);
  EXPECT_NE(shortest[1], shortest[2]);
  // A row's start pose drives it again with `run --set car.start`: the same path.
  auto drawn = named(rows[0], rows[3]);
  const CliResult again = runLightnav("run " + kRoom + " --target t1 --set 'car.start=" + drawn["start_x_m"] + " " +
                                      drawn["start_y_m"] + " " + drawn["start_yaw_deg"] + "' --out " + dir + "/again");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NEAR(std::stod(readFlatJson(dir + "/again/metrics.json")["path_length_m"]), std::stod(drawn["path_length_m"]), 1e-6);
  for (const char* bad : {"--starts -1", "--starts two", "--pipeline maybe"}) {
    const CliResult e = runLightnav("bench " + kRoom + " --planners cbf --targets t1 " + std::string(bad) + " --out " + dir + "/bad");
    EXPECT_EQ(e.exit_code, 2) << bad;
    EXPECT_EQ(std::count(e.err.begin(), e.err.end(), '\n'), 1) << e.err;
    EXPECT_FALSE(pathExists(dir + "/bad"));
  }
}

// --pipeline full: the room mapped by exploring first (a `lightnav map` folder under maps/), then
// each target driven from its atlas, the car not told where it starts (it relocalises), on the
// tracker's pose with the TEB; the rows carry the map's columns and the run's relocalisation error.
TEST(Bench, FullPipelineMapsTheRoomThenDrivesFromItsAtlas) {
  LIGHTNAV_SKIP_UNDER_ASAN("a room explored, then two tracked runs");
  const std::string dir = scratchDir("bench_pipeline") + "/b";
  const std::string room = std::string(LIGHTNAV_SOURCE_DIR) + "/tests/data/scenarios/pocket_room.ini";
  const CliResult r = runLightnav("bench " + room + " --pipeline full --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto map = readFlatJson(dir + "/maps/pocket_room/metrics.json");  // written last: a complete folder
  ASSERT_FALSE(map.empty());
  EXPECT_EQ(map["strategy"], "explore");
  const auto rows = lines(readFile(dir + "/bench.csv"));
  ASSERT_EQ(rows.size(), 3u);  // the room's start and one drawn start (the default)
  for (std::size_t i = 1; i < rows.size(); ++i) {
    auto f = named(rows[0], rows[i]);
    EXPECT_EQ(f["start"], i == 1 ? "scenario" : "drawn1");
    EXPECT_EQ(f["goal_reached"], "true") << rows[i];
    EXPECT_EQ(f["collisions"], "0") << rows[i];
    EXPECT_LT(std::stod(f["reloc_error_m"]), 0.1) << rows[i];  // relocalised in the atlas within 10 cm
    EXPECT_EQ(f["map_reason"], "done");                        // the map's columns: the map's metrics
    EXPECT_NEAR(std::stod(f["coverage"]), std::stod(map["coverage"]), 1e-6);
    EXPECT_NEAR(std::stod(f["occupied_iou"]), std::stod(map["occupied_iou"]), 1e-6);
    EXPECT_GE(std::stod(f["coverage"]), 0.95);
  }
  const std::string md = readFile(dir + "/bench.md");
  EXPECT_NE(md.find("## Full pipeline: the maps"), std::string::npos) << md;
  EXPECT_NE(md.find("| drawn | 1/1 | 0 | 0 |"), std::string::npos) << md;
}
