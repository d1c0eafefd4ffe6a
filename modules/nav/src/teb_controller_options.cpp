#include "lightnav/nav/teb_controller.h"

namespace lightnav::nav {

TebControllerOptions TebControllerOptions::load(const Config& config) {
  TebControllerOptions o;
  o.teb = local::TebOptions::load(config);
  ConfigSection s = config.section("teb_controller");
  const auto pos = NumberRule::positiveValue();
  o.uncertainty_factor = s.number("uncertainty_factor", o.uncertainty_factor, NumberRule::between(0.0, 10.0));
  o.final_turn_gain = s.number("final_turn_gain", o.final_turn_gain, pos);
  o.mapped_outline_spacing = s.number("mapped_outline_spacing", o.mapped_outline_spacing, NumberRule::between(0.01, 1.0));
  o.mapped_obstacle_range = s.number("mapped_obstacle_range", o.mapped_obstacle_range, pos);
  o.replan_period = s.number("replan_period", o.replan_period, NumberRule::between(0.05, 3600.0));
  s.rejectUnreadKeys();
  return o;
}

}  // namespace lightnav::nav
