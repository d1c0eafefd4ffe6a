#include "lightnav/local/teb_options.h"

#include "lightnav/common/text.h"

namespace lightnav::local {

TebOptions TebOptions::load(const Config& config) {
  TebOptions o;
  ConfigSection s = config.section("teb");
  const auto pos = NumberRule::positiveValue();
  o.dt_ref = s.number("dt_ref", o.dt_ref, NumberRule::between(0.01, 5.0));
  o.dt_hysteresis = s.number("dt_hysteresis", o.dt_hysteresis, NumberRule::between(0.0, 5.0));
  if (o.dt_hysteresis >= o.dt_ref)
    s.fail("dt_hysteresis", "must be smaller than dt_ref (expected < " + formatNumber(o.dt_ref) + " s)");
  o.dt_min = s.number("dt_min", o.dt_min, NumberRule::between(1e-3, 5.0));
  o.dt_max = s.number("dt_max", o.dt_max, NumberRule::between(1e-3, 60.0));
  if (o.dt_min > o.dt_ref - o.dt_hysteresis)
    s.fail("dt_min", "must not exceed dt_ref - dt_hysteresis (expected <= " +
                         formatNumber(o.dt_ref - o.dt_hysteresis) + " s)");
  if (o.dt_max < o.dt_ref + o.dt_hysteresis)
    s.fail("dt_max", "must be at least dt_ref + dt_hysteresis (expected >= " +
                         formatNumber(o.dt_ref + o.dt_hysteresis) + " s)");
  o.max_pose_separation = s.number("max_pose_separation", o.max_pose_separation, NumberRule::between(0.01, 10.0));
  o.min_samples = int(s.integer("min_samples", o.min_samples, 3, 1000));
  o.max_samples = int(s.integer("max_samples", o.max_samples, 3, 1000));
  if (o.max_samples < o.min_samples)
    s.fail("max_samples", "smaller than min_samples (expected >= " + std::to_string(o.min_samples) + ")");
  o.max_global_plan_lookahead_dist =
      s.number("max_global_plan_lookahead_dist", o.max_global_plan_lookahead_dist, NumberRule::between(0.05, 100.0));
  o.reinit_distance = s.number("reinit_distance", o.reinit_distance, pos);
  o.acc_lim_x = s.number("acc_lim_x", o.acc_lim_x, pos);
  o.acc_lim_theta = s.number("acc_lim_theta", o.acc_lim_theta, pos);
  o.min_obstacle_dist = s.number("min_obstacle_dist", o.min_obstacle_dist, NumberRule::between(0.0, 10.0));
  o.obstacle_range = s.number("obstacle_range", o.obstacle_range, pos);
  o.weight_optimaltime = s.number("weight_optimaltime", o.weight_optimaltime, NumberRule::atLeast(0));
  o.weight_dt_ref = s.number("weight_dt_ref", o.weight_dt_ref, NumberRule::atLeast(0));
  o.weight_viapoint = s.number("weight_viapoint", o.weight_viapoint, NumberRule::atLeast(0));
  o.weight_acc_lim_x = s.number("weight_acc_lim_x", o.weight_acc_lim_x, NumberRule::atLeast(0));
  o.weight_acc_lim_theta = s.number("weight_acc_lim_theta", o.weight_acc_lim_theta, NumberRule::atLeast(0));
  o.max_iterations = int(s.integer("max_iterations", o.max_iterations, 1, 100000));
  o.solver_tolerance = s.number("solver_tolerance", o.solver_tolerance, NumberRule::between(1e-12, 1e-1));
  o.warm_start = s.flag("warm_start", o.warm_start);
  o.exact_hessian = s.flag("exact_hessian", o.exact_hessian);
  o.linear_solver = s.choice("linear_solver", o.linear_solver, {"ldl", "mumps"});
  s.rejectUnreadKeys();
  return o;
}

}  // namespace lightnav::local
