#include "lightnav/mapping/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lightnav::mapping {

OccupancyGrid OccupancyGrid::covering(const MapExtent& e, double resolution, float p) {
  if (!(resolution > 0) || !(e.max_x > e.min_x) || !(e.max_y > e.min_y))
    throw std::invalid_argument("OccupancyGrid::covering: empty extent or non-positive resolution");
  OccupancyGrid g;
  g.resolution = resolution;
  // Whole cells, the origin on a multiple of the resolution so that grids of one room line up.
  const double x0 = std::floor(e.min_x / resolution + 1e-9) * resolution;
  const double y0 = std::floor(e.min_y / resolution + 1e-9) * resolution;
  g.origin_x = x0;
  g.origin_y = y0;
  g.width = int(std::ceil((e.max_x - x0) / resolution - 1e-9));
  g.height = int(std::ceil((e.max_y - y0) / resolution - 1e-9));
  g.occupancy.assign(g.cellCount(), p);
  return g;
}

bool OccupancyGrid::cellOf(const Vec2& p, int& cx, int& cy) const {
  const double fx = std::floor((p.x - origin_x) / resolution);
  const double fy = std::floor((p.y - origin_y) / resolution);
  if (!(fx >= 0 && fy >= 0 && fx < width && fy < height)) return false;
  cx = int(fx);
  cy = int(fy);
  return true;
}

Vec2 OccupancyGrid::cellCenter(int cx, int cy) const {
  return {origin_x + (cx + 0.5) * resolution, origin_y + (cy + 0.5) * resolution};
}

CellState OccupancyGrid::stateOf(float p) const {
  if (p > occupied_thresh) return CellState::Occupied;
  if (p < free_thresh) return CellState::Free;
  return CellState::Unknown;
}

std::size_t OccupancyGrid::countCells(CellState s) const {
  return std::size_t(std::count_if(occupancy.begin(), occupancy.end(), [&](float p) { return stateOf(p) == s; }));
}

}  // namespace lightnav::mapping
