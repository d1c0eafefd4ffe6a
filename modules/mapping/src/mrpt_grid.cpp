#include "mrpt_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lightnav::mapping {

namespace {

using Map = mrpt::maps::COccupancyGridMap2D;

// P(occupied) of every MRPT cell value, increasing with the index (the cell holds free-ness).
struct OccupancyOfCellValues {
  std::vector<float> p;  // p[i] for cell value CELLTYPE_MAX - i
  OccupancyOfCellValues() {
    for (int v = Map::OCCGRID_CELLTYPE_MAX; v >= Map::OCCGRID_CELLTYPE_MIN; --v)
      p.push_back(1.0f - Map::l2p(Map::cellType(v)));
  }
  // The cell value whose occupancy is nearest to `occ` and has the same state under the grid's
  // thresholds (MRPT's own p2l quantises p on a coarser table: p2l(l2p(l)) != l for most l).
  Map::cellType valueFor(float occ, const OccupancyGrid& g) const {
    std::size_t i = std::size_t(std::lower_bound(p.begin(), p.end(), occ) - p.begin());
    if (i == p.size() || (i > 0 && occ - p[i - 1] < p[i] - occ)) i = i == 0 ? 0 : i - 1;
    const CellState want = g.stateOf(occ);
    for (std::size_t step = 0; step < p.size() && g.stateOf(p[i]) != want; ++step) {
      if (want == CellState::Occupied || (want == CellState::Unknown && g.stateOf(p[i]) == CellState::Free))
        i = std::min(i + 1, p.size() - 1);
      else
        i = i == 0 ? 0 : i - 1;
    }
    return Map::cellType(Map::OCCGRID_CELLTYPE_MAX - int(i));
  }
};

}  // namespace

void copyToMrpt(const OccupancyGrid& g, mrpt::maps::COccupancyGridMap2D& map) {
  map.setSize(float(g.origin_x), float(g.origin_x + g.width * g.resolution), float(g.origin_y),
              float(g.origin_y + g.height * g.resolution), float(g.resolution), 0.5f);
  if (int(map.getSizeX()) != g.width || int(map.getSizeY()) != g.height ||
      std::abs(map.getXMin() - g.origin_x) > 1e-4 || std::abs(map.getYMin() - g.origin_y) > 1e-4)
    throw std::logic_error("copyToMrpt: MRPT rounded the grid's bounds (origin not a multiple of the resolution)");
  static const OccupancyOfCellValues table;
  for (int cy = 0; cy < g.height; ++cy) {
    Map::cellType* row = map.getRow(cy);  // public raw access (setRawCell is protected)
    for (int cx = 0; cx < g.width; ++cx) row[cx] = table.valueFor(g.occupancy[g.index(cx, cy)], g);
  }
}

OccupancyGrid copyFromMrpt(const mrpt::maps::COccupancyGridMap2D& map, double occupied_thresh, double free_thresh) {
  OccupancyGrid g;
  // MRPT keeps these as floats: back to the micrometre they were set at (0.025f is 0.0250000004).
  const auto micro = [](float v) { return std::round(double(v) * 1e6) / 1e6; };
  g.resolution = micro(map.getResolution());
  g.origin_x = micro(map.getXMin());
  g.origin_y = micro(map.getYMin());
  g.width = int(map.getSizeX());
  g.height = int(map.getSizeY());
  g.occupied_thresh = occupied_thresh;
  g.free_thresh = free_thresh;
  g.occupancy.resize(g.cellCount());
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) g.occupancy[g.index(cx, cy)] = 1.0f - map.getCell(cx, cy);
  return g;
}

}  // namespace lightnav::mapping
