// settings.ini: a run writes every setting it used, defaults included, and `lightnav run
// settings.ini` repeats the run byte for byte (only the wall-clock fields of metrics.json differ).
#include <gtest/gtest.h>

#include "cli_runner.h"
#include "sanitizers.h"

using namespace lightnav::testutil;

namespace {

std::string scenario(const std::string& name) { return std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/" + name; }

void expectSameRun(const std::string& a, const std::string& b) {
  for (const char* f : {"trajectory.csv", "plan.csv", "settings.ini"})
    EXPECT_EQ(readFile(a + "/" + f), readFile(b + "/" + f)) << f << " differs";
  auto ma = readFlatJson(a + "/metrics.json"), mb = readFlatJson(b + "/metrics.json");
  for (const char* timing : {"plan_time_ms", "wall_time_s", "real_time_factor"}) ma.erase(timing), mb.erase(timing);
  EXPECT_EQ(ma, mb);
}

}  // namespace

TEST(SettingsIni, RepeatsARunWithOverridesSeedAndTarget) {
  LIGHTNAV_SKIP_UNDER_ASAN("two TEB runs repeated for their bytes");
  const std::string dir = scratchDir("settings_ini");
  // Not the first target, a seed and overrides from the command line, the TEB (camera rendered).
  const CliResult first = runLightnav("run " + scenario("paper_room.ini") +
                                      " --target t2 --seed 7 --local-planner teb --set car.v_max=0.4 --set teb.dt_ref=0.25 --out " +
                                      dir + "/first");
  ASSERT_TRUE(first.exit_code == 0 || first.exit_code == 3) << first.err;
  const std::string settings = readFile(dir + "/first/settings.ini");
  for (const char* line : {"target = t2", "seed = 7", "local_planner = teb", "v_max = 0.4", "dt_ref = 0.25", "[vslam]",
                           "[planner.voronoi]", "[local_layer]"})
    EXPECT_NE(settings.find(line), std::string::npos) << "settings.ini lacks '" << line << "'";
  const CliResult again = runLightnav("run " + dir + "/first/settings.ini --out " + dir + "/again");
  ASSERT_EQ(again.exit_code, first.exit_code) << again.err;
  expectSameRun(dir + "/first", dir + "/again");
}

TEST(SettingsIni, RepeatsACameraTrackedRun) {
  LIGHTNAV_SKIP_UNDER_ASAN("two tracked runs repeated for their bytes");
  const std::string dir = scratchDir("settings_ini_vslam");
  const CliResult first =
      runLightnav("run " + scenario("paper_room.ini") + " --target t1 --localization vslam --set vslam.features=800 --out " + dir + "/first");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const CliResult again = runLightnav("run " + dir + "/first/settings.ini --out " + dir + "/again");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  expectSameRun(dir + "/first", dir + "/again");
  EXPECT_EQ(readFile(dir + "/first/tracker.txt"), readFile(dir + "/again/tracker.txt"));
}
