// lightnav map: the mapping drive (nav/mapping_drive.h) and its files (report/map_outputs.h).
#include <cstdio>
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "lightnav/common/error.h"
#include "lightnav/studies/mapping_drive.h"
#include "lightnav/studies/mapping_route.h"
#include "lightnav/report/map_outputs.h"
#include "output_dir.h"
#include "progress_bar.h"
#include "scenario_args.h"

namespace lightnav::cli {
namespace {

std::vector<OptionSpec> mapOptionSpecs() {
  std::vector<OptionSpec> specs = {
      {"seed", true, false, "N: overrides [scenario] seed"},
      {"set", true, true, "SECTION.KEY=VALUE: override any scenario key (repeatable), e.g. mapping.route=..."},
      {"out", true, false, "DIR for the map's files (default runs/<scenario>-map)"},
      {"help", false, false, "show this help"},
  };
  return specs;
}

}  // namespace

int mapCommand(const std::vector<std::string>& argv) {
  const auto specs = mapOptionSpecs();
  const Args args(argv, "map", specs);
  if (args.has("help")) {
    std::cout << "usage: lightnav map SCENARIO.ini [options]\n"
                 "Drives the car along the [mapping] route (default: a loop along the walls, then lanes across the\n"
                 "room, each left onto the loop the way the loop went, so loops close) on the camera tracker's pose\n"
                 "and builds the map from the camera's depth at the estimated poses: grid.pgm + grid.yaml (ROS\n"
                 "map_server), grid.gridmap (MRPT), costmap.png, obstacles.csv, route.csv, trajectory.csv, map.png,\n"
                 "metrics.json. Exit 0: route done and the map complete (coverage >= [mapping] min_coverage); 3: not\n"
                 "(reason incomplete, collision or lost in metrics.json; the files are written all the same); 2: bad input.\n\n"
              << optionsHelp(specs);
    return 0;
  }
  if (args.positional().size() != 1) throw Error("map: expected one SCENARIO.ini (see lightnav map --help)");
  const world::Scenario s = loadScenarioFromArgs(args.positional()[0], args);  // --seed, --set
  ConfigSection section = s.config.section("mapping");
  const studies::MappingRouteOptions routeOptions = studies::MappingRouteOptions::readFrom(section, s);
  const mapping::MappingOptions options = mapping::MappingOptions::loadFrom(section);
  const std::vector<Vec2> route = studies::mappingRoute(s, routeOptions);
  if (route.empty()) throw Error(s.source + ": [mapping] the default route has no free waypoint (set route = x1 y1 ...)");
  const std::string dir = args.value("out").value_or("runs/" + s.name + "-map");
  checkOutputDirUsable(dir);

  studies::MappingDriveResult r;
  {
    ProgressBar bar(route.size());  // on a terminal only; its line ends before the summary
    r = studies::runMappingDrive(s, options, route, [&](const studies::MappingProgress& p) {
      char label[160];  // the bar shows the waypoints reached
      std::snprintf(label, sizeof label, "%.0f s simulated, %zu frames, %zu lost", p.sim_time_s, p.frames, p.lost_frames);
      bar.update(p.waypoint, label);
    });
  }
  const report::MapResult m = report::evaluateMapDrive(s, r, options);
  // Only a complete map is a success: a drive that kept its tracker but left too much of the free
  // floor unseen ends as incomplete (exit 3), its files written all the same.
  if (r.reason == "done" && m.evaluation.coverage < routeOptions.min_coverage) r.reason = "incomplete";
  report::writeMapOutputs(dir, s, r, options, m);
  char line[400];
  std::snprintf(line, sizeof line,
                "lightnav: %s map: %s, %d of %zu waypoints, coverage %.3f, %zu frames (%zu lost), tracker ATE %.2f cm, "
                "%d collision(s) -> %s\n",
                s.name.c_str(), r.reason.c_str(), r.waypoints_reached, route.size(), m.evaluation.coverage, r.frames,
                r.lost_frames, r.ate_rmse_m * 100, r.collisions, dir.c_str());
  std::cerr << line;
  return r.reason == "done" ? 0 : 3;
}

}  // namespace lightnav::cli
