// [faults]: absent means no fault; each key is read with its unit; bad values and a kidnap into an
// obstacle are Errors naming [faults] KEY at scenario load.
#include <gtest/gtest.h>

#include "error_message.h"
#include "lightnav/world/faults.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

namespace {
const std::string kRoom =
    "[room]\nsize = 6 4\n[car]\nstart = 0 0 0\n[target.a]\npose = 2 1\n"
    "[obstacle.box]\nshape = box\ncenter = -2 0\nsize = 0.6 0.6 0.5\n";

world::FaultSpec faultsOf(const std::string& faults) {
  return world::FaultSpec::load(world::scenarioFromConfig(Config::fromText(kRoom + "[faults]\n" + faults, "t.ini")).config);
}

std::string loadError(const std::string& faults) {
  return test::errorMessageOf([&] { world::scenarioFromConfig(Config::fromText(kRoom + "[faults]\n" + faults, "t.ini")); });
}
}  // namespace

TEST(FaultSpec, AbsentSectionMeansNoFault) {
  const world::FaultSpec f = world::FaultSpec::load(Config::fromText(kRoom, "t.ini"));
  EXPECT_FALSE(f.any());
  EXPECT_FALSE(f.dropsFrames());
  EXPECT_FALSE(f.changesFrames());
  EXPECT_TRUE(f.blur_window.contains(0.0));
  EXPECT_TRUE(f.blur_window.contains(1e6));
}

TEST(FaultSpec, ReadsEveryKeyInItsUnit) {
  const world::FaultSpec f = faultsOf(
      "drop_probability = 0.2\ndrop_window = 1 2.5\ndepth_hole_fraction = 0.3\ndepth_hole_radius_px = 8\n"
      "depth_holes_from = 4\nblur_length_px = 9\nblur_window = 2 3\nlight_gain = 0.5\nlight_offset = -20\n"
      "light_from = 6\nkidnap_time = 3\nkidnap_pose = 1 -1 90\nmap_shift = 0.5\nmap_drop = 2\n");
  EXPECT_DOUBLE_EQ(f.drop_probability, 0.2);
  ASSERT_TRUE(f.drop_window.has_value());
  EXPECT_TRUE(f.drop_window->contains(1.0));
  EXPECT_FALSE(f.drop_window->contains(2.5));  // [begin, end)
  EXPECT_DOUBLE_EQ(f.depth_hole_fraction, 0.3);
  EXPECT_DOUBLE_EQ(f.depth_hole_radius_px, 8);
  EXPECT_DOUBLE_EQ(f.depth_holes_from, 4);
  EXPECT_EQ(f.blur_length_px, 9);
  EXPECT_FALSE(f.blur_window.contains(1.9));
  EXPECT_TRUE(f.blur_window.contains(2.0));
  EXPECT_DOUBLE_EQ(f.light_gain, 0.5);
  EXPECT_DOUBLE_EQ(f.light_offset, -20);
  EXPECT_DOUBLE_EQ(f.light_from, 6);
  ASSERT_TRUE(f.kidnap_time.has_value());
  EXPECT_DOUBLE_EQ(*f.kidnap_time, 3);
  EXPECT_DOUBLE_EQ(f.kidnap_pose.x, 1);
  EXPECT_DOUBLE_EQ(f.kidnap_pose.y, -1);
  EXPECT_NEAR(f.kidnap_pose.theta, kPi / 2, 1e-12);  // degrees in the file
  EXPECT_DOUBLE_EQ(f.map_shift, 0.5);
  EXPECT_EQ(f.map_drop, 2);
  EXPECT_TRUE(f.wrongBelief());
  EXPECT_TRUE(f.dropsFrames());
  EXPECT_TRUE(f.changesFrames());
}

TEST(FaultSpec, APoseOffsetNeedsTheTrackerToStartThere) {
  const std::string vslam = "[run]\nlocalization = vslam\n";
  const world::FaultSpec f = world::FaultSpec::load(
      world::scenarioFromConfig(Config::fromText(kRoom + vslam + "[faults]\npose_offset = 0.5\n", "t.ini")).config);
  EXPECT_DOUBLE_EQ(f.pose_offset, 0.5);
  const std::string err = loadError("pose_offset = 0.5\n");  // with the true pose (the default)
  EXPECT_NE(err.find("[faults] pose_offset"), std::string::npos) << err;
  EXPECT_NE(err.find("vslam"), std::string::npos) << err;
}

TEST(FaultSpec, BadValuesNameTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"drop_probability = 1.5\n", "[faults] drop_probability"},
      {"drop_probability = often\n", "[faults] drop_probability"},
      {"drop_window = 3 2\n", "[faults] drop_window"},
      {"drop_window = 3\n", "[faults] drop_window"},
      {"blur_window = -1 2\n", "[faults] blur_window"},
      {"depth_hole_fraction = 0.95\n", "[faults] depth_hole_fraction"},
      {"depth_hole_radius_px = 0\n", "[faults] depth_hole_radius_px"},
      {"blur_length_px = 2.5\n", "[faults] blur_length_px"},
      {"light_gain = -1\n", "[faults] light_gain"},
      {"kidnap_time = 2\n", "[faults] kidnap_pose"},          // the pose is required with a time
      {"kidnap_pose = 1 1 0\n", "[faults] kidnap_pose"},      // and a pose needs a time
      {"kidnap_time = 2\nkidnap_pose = 1 1\n", "[faults] kidnap_pose"},
      {"kidnap_time = 2\nkidnap_pose = -2 0 0\n", "[faults] kidnap_pose"},   // inside the box
      {"kidnap_time = 2\nkidnap_pose = 2.9 0 0\n", "[faults] kidnap_pose"},  // at the wall
      {"map_shift = -0.1\n", "[faults] map_shift"},
      {"map_drop = 1.5\n", "[faults] map_drop"},
      {"pose_offset = 9\n", "[faults] pose_offset"},
      {"drop_probabilty = 0.1\n", "[faults] drop_probabilty"},  // a typo is an unknown key
  };
  for (const auto& [text, expected] : cases) {
    const std::string err = loadError(text);
    EXPECT_NE(err.find(expected), std::string::npos) << text << " -> " << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;  // one line
  }
}
