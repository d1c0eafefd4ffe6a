#pragma once
// How well a mapped grid matches a simulated scenario's truth (issue 6's acceptance figures):
// the occupied cells' IoU with a rasterisation of the static obstacles' footprints (a cell is true
// when its centre lies in a footprint; cells within the extraction's wall margin of the walls are not
// counted), and, for each static obstacle, the nearest extracted rectangle's centre and size errors.
#include <string>
#include <vector>

#include "lightnav/mapping/obstacle_extraction.h"
#include "lightnav/mapping/occupancy_grid.h"
#include "lightnav/world/scenario.h"

namespace lightnav::mapping {

struct ObstacleMatch {
  std::string name;             // the scenario's obstacle
  double centre_error_m = 0;    // to the nearest extracted rectangle's centre
  double size_error_m = 0;      // max over length and width (length = the longer side)
};

struct MapEvaluation {
  double occupied_iou = 0;
  std::size_t truth_cells = 0, mapped_cells = 0;
  std::vector<ObstacleMatch> obstacles;  // static obstacles of the scenario, in its order
  double max_centre_error_m = 0, max_size_error_m = 0;
};

MapEvaluation evaluateMap(const OccupancyGrid& grid, const std::vector<ExtractedObstacle>& found,
                          const world::Scenario& truth, double wall_margin);

}  // namespace lightnav::mapping
