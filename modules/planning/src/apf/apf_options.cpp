#include "lightnav/planning/apf/apf_options.h"

namespace lightnav::planning {

ApfOptions ApfOptions::load(const Config& config) {
  ApfOptions o;
  ConfigSection s = config.section("planner.apf");
  const auto pos = NumberRule::positiveValue();
  o.dt = s.number("dt", o.dt, NumberRule::between(1e-3, 1.0));
  o.k_att = s.number("k_att", o.k_att, pos);
  o.switch_distance = s.number("switch_distance", o.switch_distance, pos);
  o.k_rep = s.number("k_rep", o.k_rep, NumberRule::atLeast(0));
  o.influence = s.number("influence", o.influence, pos);
  o.min_distance = s.number("min_distance", o.min_distance, pos);
  if (o.min_distance >= o.influence)
    s.fail("min_distance", "must be below influence = " + std::to_string(o.influence) + " m");
  o.walls = s.flag("walls", o.walls);
  o.k_heading = s.number("k_heading", o.k_heading, pos);
  o.goal_slowdown = s.number("goal_slowdown", o.goal_slowdown, NumberRule::atLeast(0));
  o.final_turn_gain = s.number("final_turn_gain", o.final_turn_gain, pos);
  s.rejectUnreadKeys();
  return o;
}

}  // namespace lightnav::planning
