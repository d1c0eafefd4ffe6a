#pragma once
// The planning problem a scenario poses for one target, with the planner seeing the prior map:
// the scenario's static obstacles marked `mapped` (unmapped and moving ones are for the local
// planner to find). With `localization = vslam` the map comes from the mapping stage instead.
#include "lightnav/planning/problem.h"
#include "lightnav/world/scenario.h"

namespace lightnav::planning {

std::vector<MapObstacle> priorMapObstacles(const world::Scenario& scenario);
PlanningProblem problemFromScenario(const world::Scenario& scenario, const world::Target& target);

}  // namespace lightnav::planning
