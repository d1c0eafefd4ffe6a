#pragma once
// Frontiers of a growing occupancy grid (Yamauchi's frontier-based exploration): free cells with an
// unknown 4-neighbour, grouped into 8-connected clusters. Driving to look at a frontier turns unknown
// floor into known floor or obstacle; a grid without frontiers inside the explored area is complete.
#include <cstddef>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/mapping/occupancy_grid.h"

namespace lightnav::mapping {

struct Frontier {
  std::vector<std::size_t> cells;  // grid indices (OccupancyGrid::index), in grid order
  Vec2 centroid;                   // mean of the cells' centres (m)
};

// The frontier clusters of `grid` whose cells' centres lie inside `area` (e.g. the room's inner faces
// less a margin: the unknown behind a wall is no frontier), with at least `min_cells` cells each (a
// lone free cell next to an unobserved one is noise, not a place to go). In grid order of their
// first cell: deterministic.
std::vector<Frontier> findFrontiers(const OccupancyGrid& grid, const MapExtent& area, std::size_t min_cells);

}  // namespace lightnav::mapping
