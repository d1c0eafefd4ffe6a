#include "lightnav/planning/voronoi/voronoi_options.h"

namespace lightnav::planning {

VoronoiOptions VoronoiOptions::load(const Config& config) {
  VoronoiOptions o;
  ConfigSection s = config.section("planner.voronoi");
  const auto pos = NumberRule::positiveValue();
  o.dt = s.number("dt", o.dt, NumberRule::between(1e-3, 1.0));
  o.resolution = s.number("resolution", o.resolution, NumberRule::between(0.005, 1.0));
  o.smoothing = s.number("smoothing", o.smoothing, NumberRule::between(0, 5));
  o.lookahead = s.number("lookahead", o.lookahead, NumberRule::between(0.01, 5));
  o.turn_in_place_deg = s.number("turn_in_place_deg", o.turn_in_place_deg, NumberRule::between(1, 180));
  o.turn_gain = s.number("turn_gain", o.turn_gain, pos);
  o.goal_slowdown = s.number("goal_slowdown", o.goal_slowdown, NumberRule::atLeast(0));
  o.final_turn_gain = s.number("final_turn_gain", o.final_turn_gain, pos);
  s.rejectUnreadKeys();
  return o;
}

}  // namespace lightnav::planning
