#include "map_making.h"

#include "lightnav/common/error.h"

namespace lightnav::cli {

MapPlan planMap(const world::Scenario& s) {
  ConfigSection section = s.config.section("mapping");
  MapPlan plan;
  plan.route_options = studies::MappingRouteOptions::readFrom(section, s);
  plan.exploration = studies::ExplorationOptions::readFrom(section);
  plan.options = mapping::MappingOptions::loadFrom(section);
  plan.explore = plan.route_options.strategy == studies::MappingRouteOptions::Strategy::Explore;
  if (!plan.explore) {
    plan.route = studies::mappingRoute(s, plan.route_options);
    if (plan.route.empty()) throw Error(s.source + ": [mapping] the default route has no free waypoint (set route = x1 y1 ...)");
  }
  return plan;
}

MadeMap makeMap(const world::Scenario& s, const MapPlan& plan, const std::string& dir,
                const std::function<void(const studies::MappingProgress&)>& progress) {
  MadeMap made;
  made.drive = plan.explore ? studies::runExplorationDrive(s, plan.options, plan.exploration, progress)
                            : studies::runMappingDrive(s, plan.options, plan.route, progress);
  made.map = report::evaluateMapDrive(s, made.drive, plan.options);
  // Only a complete map is a success: a drive that kept its tracker but left too much of the free
  // floor unseen ends as incomplete, its files written all the same.
  if (made.drive.reason == "done" && made.map.evaluation.coverage < plan.route_options.min_coverage)
    made.drive.reason = "incomplete";
  report::writeMapOutputs(dir, s, made.drive, plan.options, made.map);
  return made;
}

}  // namespace lightnav::cli
