#pragma once
// What `lightnav map` does after its command line, shared with `lightnav bench --pipeline full`:
// the scenario's [mapping] read once (MapPlan), the drive by its strategy, the map evaluated against
// the truth, the reason "incomplete" for a map below [mapping] min_coverage, and the folder written.
#include <functional>
#include <string>
#include <vector>

#include "lightnav/mapping/mapping_options.h"
#include "lightnav/report/map_outputs.h"
#include "lightnav/studies/exploration.h"
#include "lightnav/studies/mapping_drive.h"
#include "lightnav/studies/mapping_route.h"

namespace lightnav::cli {

struct MapPlan {
  studies::MappingRouteOptions route_options;
  studies::ExplorationOptions exploration;
  mapping::MappingOptions options;
  bool explore = true;
  std::vector<Vec2> route;  // the route strategy's waypoints
};

// Throws lightnav::Error for a bad [mapping] section or a route without a free waypoint.
MapPlan planMap(const world::Scenario& s);

struct MadeMap {
  studies::MappingDriveResult drive;  // reason: done | incomplete | collision | lost
  report::MapResult map;
  bool complete() const { return drive.reason == "done"; }
};

// Drives, evaluates and writes the map folder `dir` (its files written all the same when the map is
// not complete). `progress` (may be empty) is told where the drive is.
MadeMap makeMap(const world::Scenario& s, const MapPlan& plan, const std::string& dir,
                const std::function<void(const studies::MappingProgress&)>& progress = {});

}  // namespace lightnav::cli
