#include "lightnav/nav/local_obstacle_layer.h"

#include "lightnav/common/text.h"

namespace lightnav::nav {

LocalObstacleLayerOptions LocalObstacleLayerOptions::load(const Config& config) {
  LocalObstacleLayerOptions o;
  ConfigSection s = config.section("local_layer");
  const auto pos = NumberRule::positiveValue();
  o.resolution = s.number("resolution", o.resolution, NumberRule::between(0.01, 1.0));
  o.range = s.number("range", o.range, NumberRule::between(0.1, 50.0));
  o.z_min = s.number("z_min", o.z_min, NumberRule::between(-1.0, 5.0));
  o.z_max = s.number("z_max", o.z_max, NumberRule::between(-1.0, 5.0));
  if (o.z_max <= o.z_min) s.fail("z_max", "must be above z_min (expected > " + formatNumber(o.z_min) + " m)");
  o.pixel_stride = int(s.integer("pixel_stride", o.pixel_stride, 1, 64));
  o.known_margin = s.number("known_margin", o.known_margin, NumberRule::between(0.0, 2.0));
  o.wall_margin = s.number("wall_margin", o.wall_margin, NumberRule::between(0.0, 2.0));
  o.memory = s.number("memory", o.memory, NumberRule::between(0.1, 600.0));
  o.min_area = s.number("min_area", o.min_area, NumberRule::atLeast(0));
  o.estimate_velocity = s.flag("estimate_velocity", o.estimate_velocity);
  o.velocity_window = s.number("velocity_window", o.velocity_window, pos);
  o.association_distance = s.number("association_distance", o.association_distance, pos);
  o.min_speed = s.number("min_speed", o.min_speed, NumberRule::atLeast(0));
  o.max_speed = s.number("max_speed", o.max_speed, pos);
  if (o.max_speed < o.min_speed)
    s.fail("max_speed", "must be at least min_speed (expected >= " + formatNumber(o.min_speed) + " m/s)");
  s.rejectUnreadKeys();
  return o;
}

}  // namespace lightnav::nav
