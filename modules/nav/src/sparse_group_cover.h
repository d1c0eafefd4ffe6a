#pragma once
// Shapes for a group of occupied cells that fills its rectangle only sparsely (an L of cells; a wall
// and a table edge seen at a slightly wrong pose and merged into one group): discs and rectangles
// over the occupied cells, block by block, instead of over the whole rectangle, whose discs would
// close the free space inside it (a vslam soak room's goal was covered so, docs/RELIABILITY.md).
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/mapping/occupancy_grid.h"

namespace lightnav::nav {

struct CellBlockCover {
  std::vector<OrientedRect> parts;  // one per block: the bounding box of its occupied cells
  std::vector<Circle> circles;      // one per block: the disc through that box's corners
};

// The occupied cells of `grid` inside `rect` and farther than `wall_margin` from the walls of `room`,
// grouped into square blocks of side `block` (m) on the grid's lattice.
CellBlockCover coverOccupiedCells(const mapping::OccupancyGrid& grid, const OrientedRect& rect, double block,
                                  const mapping::MapExtent& room, double wall_margin);

}  // namespace lightnav::nav
