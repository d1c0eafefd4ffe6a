#include "lightnav/nav/depth_stop_check.h"

#include "lightnav/common/text.h"

namespace lightnav::nav {

DepthStopOptions DepthStopOptions::load(const Config& config) {
  DepthStopOptions o;
  ConfigSection s = config.section("stop_check");
  o.enabled = s.flag("enabled", o.enabled);
  o.margin = s.number("margin", o.margin, NumberRule::between(0.0, 1.0));
  o.standoff = s.number("standoff", o.standoff, NumberRule::between(0.0, 1.0));
  o.deceleration = s.number("deceleration", o.deceleration, NumberRule::between(0.01, 20.0));
  o.latency = s.number("latency", o.latency, NumberRule::between(0.0, 2.0));
  o.z_min = s.number("z_min", o.z_min, NumberRule::between(-1.0, 5.0));
  o.z_max = s.number("z_max", o.z_max, NumberRule::between(-1.0, 5.0));
  if (o.z_max <= o.z_min) s.fail("z_max", "must be above z_min (expected > " + formatNumber(o.z_min) + " m)");
  o.range = s.number("range", o.range, NumberRule::between(0.1, 50.0));
  o.memory = s.number("memory", o.memory, NumberRule::between(0.0, 60.0));
  o.min_depth = s.number("min_depth", o.min_depth, NumberRule::between(0.0, 5.0));
  o.pixel_stride = int(s.integer("pixel_stride", o.pixel_stride, 1, 64));
  o.point_cell = s.number("point_cell", o.point_cell, NumberRule::between(0.001, 0.2));
  s.rejectUnreadKeys();
  return o;
}

}  // namespace lightnav::nav
