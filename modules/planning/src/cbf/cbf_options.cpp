#include "lightnav/planning/cbf/cbf_options.h"

#include <cmath>

#include "lightnav/common/text.h"

namespace lightnav::planning {

CbfOptions CbfOptions::load(const Config& config) {
  CbfOptions o;
  ConfigSection s = config.section("planner.cbf");
  const auto pos = NumberRule::positiveValue();
  o.dt = s.number("dt", o.dt, NumberRule::between(1e-3, 1.0));
  o.p1 = s.number("p1", o.p1, pos);
  o.p2 = s.number("p2", o.p2);
  o.p3 = s.number("p3", o.p3, pos);
  o.p4 = s.number("p4", o.p4);
  o.p5 = s.number("p5", o.p5, pos);
  // Positive definite iff all leading principal minors are positive (Sylvester).
  const double m2 = o.p1 * o.p3;
  const double m3 = o.p1 * (o.p3 * o.p5 - o.p4 * o.p4) + o.p2 * (-o.p3 * o.p2);
  if (!(m2 > 0 && m3 > 0))
    s.fail("p5", "P = [[p1,0,p2],[0,p3,p4],[p2,p4,p5]] is not positive definite (expected p1 p3 p5 > p1 p4^2 + p3 p2^2)");
  o.clf_class_k = s.choice("clf_class_k", o.clf_class_k, {"linear", "sqrt"});
  o.clf_rate = s.number("clf_rate", o.clf_rate, pos);
  o.cbf_rate = s.number("cbf_rate", o.cbf_rate, pos);
  o.h_v = s.number("h_v", o.h_v, pos);
  o.h_omega = s.number("h_omega", o.h_omega, pos);
  o.q_v = s.number("q_v", o.q_v, NumberRule::atLeast(0));
  o.q_omega = s.number("q_omega", o.q_omega, NumberRule::atLeast(0));
  o.turn_bias = s.number("turn_bias", o.turn_bias, NumberRule::between(-0.5, 0.5));
  o.relax_weight = s.number("relax_weight", o.relax_weight, pos);
  o.heading_reference = s.choice("heading_reference", o.heading_reference, {"bearing", "fixed"});
  o.barrier_point = s.choice("barrier_point", o.barrier_point, {"center", "lookahead", "both"});
  o.lookahead = s.number("lookahead", o.lookahead, NumberRule::between(0, 2));
  if (o.barrier_point != "center" && o.lookahead <= 0)
    s.fail("lookahead", "0 with barrier_point = " + o.barrier_point + " (expected > 0 m)");
  o.lookahead_inflate = s.flag("lookahead_inflate", o.lookahead_inflate);
  o.walls = s.flag("walls", o.walls);
  o.obstacle_range = s.number("obstacle_range", o.obstacle_range, pos);
  o.solver = s.choice("solver", o.solver, {"active_set", "ipopt"});
  o.guide = s.choice("guide", o.guide, {"grid", "none"});
  o.guide_resolution = s.number("guide_resolution", o.guide_resolution, NumberRule::between(0.01, 1.0));
  o.guide_margin = s.number("guide_margin", o.guide_margin, NumberRule::between(0, 2));
  o.guide_max_detour = s.number("guide_max_detour", o.guide_max_detour, NumberRule::between(1, 100));
  o.guide_lookahead = s.number("guide_lookahead", o.guide_lookahead, NumberRule::between(0.1, 10));
  o.guide_stall_time = s.number("guide_stall_time", o.guide_stall_time, NumberRule::between(0, 60));
  o.final_turn_gain = s.number("final_turn_gain", o.final_turn_gain, pos);
  s.rejectUnreadKeys();
  return o;
}

}  // namespace lightnav::planning
