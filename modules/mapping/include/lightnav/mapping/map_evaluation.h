#pragma once
// How well a mapped grid matches a simulated scenario's truth: the occupied cells' IoU with a
// rasterisation of the static obstacles' footprints (a cell is true when its centre lies in a
// footprint; cells within the extraction's wall margin of the walls are not counted); the coverage,
// the share of the free floor the car can reach that the grid observed; and, for each static
// obstacle, the nearest extracted rectangle's centre and size errors.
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
  // The free floor: cells inside the walls (less the wall margin) outside every static obstacle's
  // footprint, connected to the car's start through such cells (4-neighbours); coverage is the
  // share of them the grid holds as free or occupied (not unknown).
  double coverage = 0;
  std::size_t free_cells = 0, observed_free_cells = 0;
  std::vector<ObstacleMatch> obstacles;  // static obstacles of the scenario, in its order
  double max_centre_error_m = 0, max_size_error_m = 0;
};

MapEvaluation evaluateMap(const OccupancyGrid& grid, const std::vector<ExtractedObstacle>& found,
                          const world::Scenario& truth, double wall_margin);

}  // namespace lightnav::mapping
