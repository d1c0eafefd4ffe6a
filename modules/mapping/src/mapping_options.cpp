// Every [mapping] key: its default, unit and valid range (documented in docs/scenario-format.md).
#include "lightnav/mapping/mapping_options.h"

#include "lightnav/common/text.h"

namespace lightnav::mapping {

GridBuilderOptions GridBuilderOptions::readFrom(ConfigSection& s) {
  GridBuilderOptions o;
  o.resolution = s.number("resolution", o.resolution, NumberRule::between(0.005, 1.0));
  o.z_min = s.number("z_min", o.z_min, NumberRule::between(-10, 10));
  o.z_max = s.number("z_max", o.z_max, NumberRule::between(-10, 10));
  if (o.z_max <= o.z_min)
    s.fail("z_max", formatNumber(o.z_max) + " is not above z_min " + formatNumber(o.z_min) +
                        " (expected z_max > z_min, in metres)");
  o.range_max = s.number("range_max", o.range_max, NumberRule::between(0.1, 65.535));
  o.pixel_stride = int(s.integer("pixel_stride", o.pixel_stride, 1, 64));
  o.hit_probability = s.number("hit_probability", o.hit_probability, NumberRule::between(0.5, 0.99));
  o.miss_probability = s.number("miss_probability", o.miss_probability, NumberRule::between(0.01, 0.5));
  o.free_needs_full_band = s.flag("free_needs_full_band", o.free_needs_full_band);
  o.ray_casting = s.choice("ray_casting", "own", {"own", "mrpt_scan"}) == "mrpt_scan"
                      ? GridBuilderOptions::RayCasting::MrptScan
                      : GridBuilderOptions::RayCasting::Own;
  o.occupied_thresh = s.number("occupied_thresh", o.occupied_thresh, NumberRule::between(0.5, 1.0));
  o.free_thresh = s.number("free_thresh", o.free_thresh, NumberRule::between(0.0, 0.5));
  if (o.free_thresh >= o.occupied_thresh)
    s.fail("free_thresh", formatNumber(o.free_thresh) + " is not below occupied_thresh " +
                              formatNumber(o.occupied_thresh) + " (expected a probability below it)");
  o.fill_holes_max_area = s.number("fill_holes_max_area", o.fill_holes_max_area, NumberRule::between(0, 1e4));
  return o;
}

CostmapOptions CostmapOptions::readFrom(ConfigSection& s) {
  CostmapOptions o;
  o.inscribed_radius = s.number("inscribed_radius", o.inscribed_radius, NumberRule::between(0, 10));
  o.inflation_radius = s.number("inflation_radius", o.inflation_radius, NumberRule::between(0, 20));
  if (o.inflation_radius < o.inscribed_radius)
    s.fail("inflation_radius", formatNumber(o.inflation_radius) + " is below inscribed_radius " +
                                   formatNumber(o.inscribed_radius) + " (expected at least it, in metres)");
  o.cost_scaling_factor = s.number("cost_scaling_factor", o.cost_scaling_factor, NumberRule::between(0, 1000));
  o.track_unknown = s.flag("track_unknown", o.track_unknown);
  return o;
}

ObstacleExtractionOptions ObstacleExtractionOptions::readFrom(ConfigSection& s) {
  ObstacleExtractionOptions o;
  o.merge_distance = s.number("merge_distance", o.merge_distance, NumberRule::between(0, 2));
  o.wall_ghost_band = s.number("wall_ghost_band", o.wall_ghost_band, NumberRule::between(0, 10));
  o.wall_ghost_min_length = s.number("wall_ghost_min_length", o.wall_ghost_min_length, NumberRule::atLeast(0));
  o.wall_ghost_max_fill = s.number("wall_ghost_max_fill", o.wall_ghost_max_fill, NumberRule::between(0, 1));
  o.wall_ghost_max_width = s.number("wall_ghost_max_width", o.wall_ghost_max_width, NumberRule::atLeast(0));
  o.min_obstacle_area = s.number("min_obstacle_area", o.min_obstacle_area, NumberRule::between(0, 100));
  o.wall_margin = s.number("wall_margin", o.wall_margin, NumberRule::between(0, 2));
  return o;
}

CircleCoverOptions CircleCoverOptions::readFrom(ConfigSection& s) {
  CircleCoverOptions o;
  const std::string cover = s.choice("circle_cover", "single", {"single", "multiple"});
  o.cover = cover == "multiple" ? CircleCover::Multiple : CircleCover::Single;
  o.max_circles = int(s.integer("max_circles", o.max_circles, 1, 64));
  return o;
}

ScanKeepingOptions ScanKeepingOptions::readFrom(ConfigSection& s) {
  ScanKeepingOptions o;
  o.min_distance = s.number("keep_scan_distance", o.min_distance, NumberRule::between(0, 1));
  o.min_angle = deg2rad(s.number("keep_scan_angle_deg", rad2deg(o.min_angle), NumberRule::between(0, 90)));
  return o;
}

MappingOptions MappingOptions::loadFrom(ConfigSection& s) {
  MappingOptions o;
  o.grid = GridBuilderOptions::readFrom(s);
  o.costmap = CostmapOptions::readFrom(s);
  o.extraction = ObstacleExtractionOptions::readFrom(s);
  o.circles = CircleCoverOptions::readFrom(s);
  o.kept_scans = ScanKeepingOptions::readFrom(s);
  s.rejectUnreadKeys();
  return o;
}

MappingOptions MappingOptions::fromConfig(const Config& config) {
  ConfigSection s = config.section("mapping");
  return loadFrom(s);
}

}  // namespace lightnav::mapping
