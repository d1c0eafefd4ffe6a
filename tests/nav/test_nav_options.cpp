// [teb_controller] and [local_layer]: the defaults load from an empty config, every bad value and
// unknown key is an Error naming [SECTION] KEY, and a value given is the value used.
#include <gtest/gtest.h>

#include "error_message.h"
#include "lightnav/nav/local_obstacle_layer.h"
#include "lightnav/nav/teb_controller.h"

using namespace lightnav;

namespace {

template <typename Load>
std::string loadError(const std::string& section, const std::string& key, const std::string& value, Load load) {
  return test::errorMessageOf([&] { load(Config::fromText("[" + section + "]\n" + key + " = " + value + "\n", "test.ini")); });
}

}  // namespace

TEST(NavOptions, DefaultsLoadFromAnEmptyConfig) {
  const nav::TebControllerOptions c = nav::TebControllerOptions::load(Config());
  const nav::TebControllerOptions dc;
  EXPECT_EQ(c.uncertainty_factor, dc.uncertainty_factor);
  EXPECT_EQ(c.final_turn_gain, dc.final_turn_gain);
  EXPECT_EQ(c.mapped_outline_spacing, dc.mapped_outline_spacing);
  EXPECT_EQ(c.mapped_obstacle_range, dc.mapped_obstacle_range);
  EXPECT_EQ(c.replan_period, dc.replan_period);
  EXPECT_EQ(c.teb.dt_ref, dc.teb.dt_ref);
  const nav::LocalObstacleLayerOptions l = nav::LocalObstacleLayerOptions::load(Config());
  const nav::LocalObstacleLayerOptions dl;
  EXPECT_EQ(l.resolution, dl.resolution);
  EXPECT_EQ(l.z_min, dl.z_min);
  EXPECT_EQ(l.z_max, dl.z_max);
  EXPECT_EQ(l.pixel_stride, dl.pixel_stride);
  EXPECT_EQ(l.memory, dl.memory);
  EXPECT_EQ(l.estimate_velocity, dl.estimate_velocity);
  EXPECT_EQ(l.max_speed, dl.max_speed);
}

TEST(NavOptions, GivenValuesAreUsed) {
  const Config c = Config::fromText(
      "[teb]\ndt_ref = 0.25\n[teb_controller]\nuncertainty_factor = 3\nreplan_period = 0.5\n"
      "[local_layer]\nmemory = 4\nestimate_velocity = false\n",
      "test.ini");
  const auto t = nav::TebControllerOptions::load(c);
  EXPECT_EQ(t.teb.dt_ref, 0.25);
  EXPECT_EQ(t.uncertainty_factor, 3.0);
  EXPECT_EQ(t.replan_period, 0.5);
  const auto l = nav::LocalObstacleLayerOptions::load(c);
  EXPECT_EQ(l.memory, 4.0);
  EXPECT_FALSE(l.estimate_velocity);
}

TEST(NavOptions, BadValuesAreErrorsNamingTheKey) {
  const auto teb = [](const Config& c) { nav::TebControllerOptions::load(c); };
  const auto layer = [](const Config& c) { nav::LocalObstacleLayerOptions::load(c); };
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"uncertainty_factor", "-1"}, {"final_turn_gain", "0"}, {"mapped_outline_spacing", "0"},
           {"mapped_obstacle_range", "abc"}, {"replan_period", "0"}, {"wobble", "1"}}) {
    const std::string msg = loadError("teb_controller", key, value, teb);
    EXPECT_NE(msg.find("[teb_controller] " + key), std::string::npos) << key << " = " << value << ": '" << msg << "'";
  }
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"resolution", "0"}, {"range", "-1"}, {"z_max", "0.01"}, {"pixel_stride", "0"}, {"memory", "0"},
           {"min_area", "-1"}, {"estimate_velocity", "maybe"}, {"velocity_window", "0"},
           {"association_distance", "0"}, {"min_speed", "-0.1"}, {"max_speed", "0.1"}, {"wobble", "1"}}) {
    const std::string msg = loadError("local_layer", key, value, layer);
    EXPECT_NE(msg.find("[local_layer] " + key), std::string::npos) << key << " = " << value << ": '" << msg << "'";
  }
}
