// lightnav map: the mapping drive (studies/mapping_drive.h) and its files (report/map_outputs.h), through map_making.h.
#include <cstdio>
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "lightnav/common/error.h"
#include "map_making.h"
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
                 "Explores the room (default): drives on the camera tracker's pose to the frontiers of the map built so\n"
                 "far, planned on that map only, until no frontier is worth a drive ([mapping] explore_time at most);\n"
                 "or, with [mapping] strategy = route, along the [mapping] route (default: a loop along the walls, then\n"
                 "lanes across the room). Builds the map from the camera's depth at the estimated poses: grid.pgm + grid.yaml (ROS\n"
                 "map_server), grid.gridmap (MRPT), costmap.png, obstacles.csv, route.csv, trajectory.csv, map.png,\n"
                 "metrics.json. Exit 0: the drive done and the map complete (coverage >= [mapping] min_coverage); 3: not\n"
                 "(reason incomplete, collision or lost in metrics.json; the files are written all the same); 2: bad input.\n\n"
              << optionsHelp(specs);
    return 0;
  }
  if (args.positional().size() != 1) throw Error("map: expected one SCENARIO.ini (see lightnav map --help)");
  const world::Scenario s = loadScenarioFromArgs(args.positional()[0], args);  // --seed, --set
  const MapPlan plan = planMap(s);
  const bool explore = plan.explore;
  const std::string dir = args.value("out").value_or("runs/" + s.name + "-map");
  checkOutputDirUsable(dir);

  MadeMap made;
  {
    // On a terminal only; its line ends before the summary. Exploring: the bar is the time budget.
    ProgressBar bar(explore ? std::size_t(plan.exploration.time_budget) : plan.route.size());
    const auto show = [&](const studies::MappingProgress& p) {
      char label[160];
      if (explore)
        std::snprintf(label, sizeof label, "%.0f s simulated, %d goals, %.1f m frontier left, %zu frames, %zu lost",
                      p.sim_time_s, p.goals, p.frontier_m, p.frames, p.lost_frames);
      else
        std::snprintf(label, sizeof label, "%.0f s simulated, %zu frames, %zu lost", p.sim_time_s, p.frames, p.lost_frames);
      bar.update(explore ? std::size_t(p.sim_time_s) : p.waypoint, label);
    };
    made = makeMap(s, plan, dir, show);
  }
  const studies::MappingDriveResult& r = made.drive;
  const report::MapResult& m = made.map;
  char drive[96];
  if (explore)
    std::snprintf(drive, sizeof drive, "explored %.0f s (%s), %d goals", r.sim_time_s, r.exploration_end.c_str(),
                  r.goals_reached + r.goals_given_up);
  else
    std::snprintf(drive, sizeof drive, "%d of %zu waypoints", r.waypoints_reached, plan.route.size());
  char line[400];
  std::snprintf(line, sizeof line,
                "lightnav: %s map: %s, %s, coverage %.3f, %zu frames (%zu lost), %zu loops closed, tracker ATE %.2f cm, "
                "%d collision(s) -> %s\n",
                s.name.c_str(), r.reason.c_str(), drive, m.evaluation.coverage, r.frames, r.lost_frames, r.loop_closures,
                r.ate_rmse_m * 100, r.collisions, dir.c_str());
  std::cerr << line;
  return made.complete() ? 0 : 3;
}

}  // namespace lightnav::cli
