#pragma once
// The planners' obstacles from a saved map (`run --atlas DIR`): the grid `lightnav map` wrote into
// DIR (grid.yaml + grid.pgm), its occupied cells grouped into rectangles by the scenario's [mapping]
// extraction options (walls left out). The planners then see only what the camera mapped.
#include <string>
#include <vector>

#include "lightnav/planning/problem.h"
#include "lightnav/world/scenario.h"

namespace lightnav::nav {

// Throws lightnav::Error "DIR/grid.yaml: ..." for a missing or damaged grid.
std::vector<planning::MapObstacle> mappedObstacles(const std::string& dir, const world::Scenario& scenario);

}  // namespace lightnav::nav
