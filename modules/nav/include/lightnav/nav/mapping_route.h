#pragma once
// The route of a mapping drive (`lightnav map`): the waypoints the car visits in turn, from the
// scenario's `[mapping] route = x1 y1 x2 y2 ...` (m), or by default a loop along the walls at
// `route_margin` from them, then lanes across the room `lane_spacing` apart (centred on the room's
// centre line, both directions), so every wall and every side of the obstacles is seen from a few
// metres. Default waypoints inside an obstacle's footprint grown by the car's safe radius are left
// out; given ones there are an error.
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/common/geometry.h"
#include "lightnav/world/scenario.h"

namespace lightnav::nav {

struct MappingRouteOptions {
  std::vector<Vec2> route;     // empty: the default route
  double route_margin = 0.75;  // (m) distance of the default loop from the walls
  double lane_spacing = 3.0;   // (m) distance between the default lanes

  // Reads route, route_margin, lane_spacing from `section` ([mapping]; other keys are left to
  // mapping::MappingOptions). Throws lightnav::Error naming the key for a bad value.
  static MappingRouteOptions readFrom(ConfigSection& section, const world::Scenario& scenario);
};

// The waypoints, in driving order (the start pose not included).
std::vector<Vec2> mappingRoute(const world::Scenario& scenario, const MappingRouteOptions& options);

}  // namespace lightnav::nav
