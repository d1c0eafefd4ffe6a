// [teb] options: the defaults load from an empty config, every bad value is an Error naming [teb] KEY.
#include <gtest/gtest.h>

#include "error_message.h"
#include "lightnav/local/teb_options.h"

using namespace lightnav;
using namespace lightnav::local;

namespace {

// The message of the Error that loading [teb] KEY = VALUE raises ("" if none).
std::string loadError(const std::string& key, const std::string& value) {
  Config c = Config::fromText("[teb]\n" + key + " = " + value + "\n", "test.ini");
  return test::errorMessageOf([&] { TebOptions::load(c); });
}

}  // namespace

TEST(TebOptions, DefaultsLoadFromAnEmptyConfig) {
  const TebOptions d;
  const TebOptions o = TebOptions::load(Config());
  EXPECT_EQ(o.dt_ref, d.dt_ref);
  EXPECT_EQ(o.dt_hysteresis, d.dt_hysteresis);
  EXPECT_EQ(o.min_samples, d.min_samples);
  EXPECT_EQ(o.max_samples, d.max_samples);
  EXPECT_EQ(o.max_global_plan_lookahead_dist, d.max_global_plan_lookahead_dist);
  EXPECT_EQ(o.acc_lim_x, d.acc_lim_x);
  EXPECT_EQ(o.acc_lim_theta, d.acc_lim_theta);
  EXPECT_EQ(o.min_obstacle_dist, d.min_obstacle_dist);
  EXPECT_EQ(o.weight_optimaltime, d.weight_optimaltime);
  EXPECT_EQ(o.weight_viapoint, d.weight_viapoint);
  EXPECT_EQ(o.obstacle_range, d.obstacle_range);
  EXPECT_EQ(o.max_iterations, d.max_iterations);
  EXPECT_EQ(o.solver_tolerance, d.solver_tolerance);
  EXPECT_EQ(o.linear_solver, d.linear_solver);
  EXPECT_EQ(o.warm_start, d.warm_start);
  EXPECT_EQ(o.exact_hessian, d.exact_hessian);
  // The defaults satisfy the load-time rules themselves.
  EXPECT_LT(d.dt_hysteresis, d.dt_ref);
  EXPECT_LE(d.dt_min, d.dt_ref - d.dt_hysteresis);
  EXPECT_GE(d.dt_max, d.dt_ref + d.dt_hysteresis);
  EXPECT_LE(d.min_samples, d.max_samples);
}

TEST(TebOptions, ReadsValues) {
  Config c = Config::fromText("[teb]\ndt_ref = 0.2\nmax_samples = 80\nwarm_start = false\nacc_lim_x = 0.8\n", "t.ini");
  const TebOptions o = TebOptions::load(c);
  EXPECT_EQ(o.dt_ref, 0.2);
  EXPECT_EQ(o.max_samples, 80);
  EXPECT_FALSE(o.warm_start);
  EXPECT_EQ(o.acc_lim_x, 0.8);
}

TEST(TebOptions, BadValuesAreErrorsNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"dt_ref", "0"},          {"dt_ref", "abc"},        {"dt_hysteresis", "0.5"},  // >= dt_ref
      {"dt_min", "0.25"},       {"dt_max", "0.1"},        {"min_samples", "2"},
      {"max_samples", "2"},     {"acc_lim_x", "-1"},      {"acc_lim_theta", "0"},
      {"min_obstacle_dist", "-0.1"}, {"obstacle_range", "0"}, {"weight_optimaltime", "-1"},
      {"weight_viapoint", "nan"}, {"max_iterations", "0"}, {"solver_tolerance", "1"},
      {"warm_start", "maybe"},  {"max_global_plan_lookahead_dist", "0"}, {"max_pose_separation", "0"},
      {"exact_hessian", "2"},   {"linear_solver", "ma27"}};
  for (const auto& [key, value] : bad) {
    const std::string msg = loadError(key, value);
    EXPECT_NE(msg.find("[teb] " + key), std::string::npos) << key << " = " << value << " gave '" << msg << "'";
  }
  const std::string unknown = loadError("dt_reff", "0.3");
  EXPECT_NE(unknown.find("[teb] dt_reff"), std::string::npos) << unknown;
}
