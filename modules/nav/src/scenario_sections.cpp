#include "lightnav/nav/scenario_sections.h"

#include "lightnav/nav/depth_stop_check.h"
#include "lightnav/nav/local_obstacle_layer.h"
#include "lightnav/nav/local_planner.h"
#include "lightnav/vslam/tracker_options.h"
#include "lightnav/world/scenario.h"

namespace lightnav::nav {

std::vector<world::SectionOwner> scenarioSections() {
  return {
      {"vslam", "vslam", [](const world::Scenario& s) { vslam::TrackerOptions::load(s.config); }},
      // Every built-in local planner reads its own sections (teb: [teb] and [teb_controller]).
      {"teb_controller", "nav", [](const world::Scenario& s) { LocalPlannerRegistry::builtin().validateSections(s.config); }},
      {"local_layer", "nav", [](const world::Scenario& s) { LocalObstacleLayerOptions::load(s.config); }},
      {"stop_check", "nav", [](const world::Scenario& s) { DepthStopOptions::load(s.config); }},
  };
}

}  // namespace lightnav::nav
