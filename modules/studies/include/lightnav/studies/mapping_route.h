#pragma once
// The route of a mapping drive (`lightnav map`): the waypoints the car visits in turn, from the
// scenario's `[mapping] route = x1 y1 x2 y2 ...` (m), or by default a loop along the walls at
// `route_margin` from them (counter-clockwise), then lanes across the room `lane_spacing` apart
// (centred on the room's centre line), each both ways by default (`lane_passes`), so every wall and
// every side of the obstacles is seen from a few metres. Each lane is entered from the loop and left onto it the way
// the loop went, and the car goes on along the loop at least `closing_length` before the next lane
// and past the start at the end: views the loop saw from the same side, where the tracker closes
// loops (a lane driven once would keep its drift). Default waypoints inside an obstacle's footprint
// grown by the car's safe radius are left out; given ones there are an error.
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/common/geometry.h"
#include "lightnav/world/scenario.h"

namespace lightnav::studies {

struct MappingRouteOptions {
  // How `lightnav map` drives: `explore` (frontier exploration, exploration.h; the default) or `route`
  // (the waypoints below, or the default wall loop and lanes). Given waypoints imply `route`.
  enum class Strategy { Explore, Route } strategy = Strategy::Explore;
  std::vector<Vec2> route;     // empty: the default route
  double route_margin = 0.75;  // (m) distance of the default loop from the walls
  double lane_spacing = 3.0;   // (m) distance between the default lanes
  double closing_length = 5.0; // (m) the default route goes on along the loop at least this far after
                               // each lane and past the start at the end (views seen before: loops close)
  int lane_passes = 2;         // default lanes driven 2: both ways (more viewpoints to relocalise from), 1: once
  // `lightnav map` succeeds only when the map observed at least this share of the free floor the car
  // can reach (mapping::MapEvaluation::coverage); below it the drive ends as `incomplete`.
  double min_coverage = 0.95;

  // Reads strategy, route, route_margin, lane_spacing, closing_length, lane_passes, min_coverage from `section` ([mapping]; other keys are left to
  // mapping::MappingOptions). Throws lightnav::Error naming the key for a bad value.
  static MappingRouteOptions readFrom(ConfigSection& section, const world::Scenario& scenario);
};

// The waypoints, in driving order (the start pose not included).
std::vector<Vec2> mappingRoute(const world::Scenario& scenario, const MappingRouteOptions& options);

}  // namespace lightnav::studies
