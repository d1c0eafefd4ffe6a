#pragma once
// The occupancy grid as a plain value type (no MRPT here): a regular grid of square cells over the
// floor plane, each holding the probability that the cell is occupied. Cells are stored row by row
// from the row at the lowest y (MRPT's and map_server's "origin is the lower-left corner" convention);
// cell (cx, cy) covers [origin_x + cx*res, origin_x + (cx+1)*res) x [origin_y + cy*res, ...).
#include <cstddef>
#include <vector>

#include "lightnav/common/geometry.h"

namespace lightnav::mapping {

// The three states a planner reads, by map_server's rule: occupied if p > occupied_thresh, free if
// p < free_thresh, unknown otherwise.
enum class CellState : unsigned char { Free, Occupied, Unknown };

// An axis-aligned area of the floor (m).
struct MapExtent {
  double min_x = -5, max_x = 5, min_y = -5, max_y = 5;
  // True when p lies at least `margin` (m) inside every side (a cell clear of the walls).
  bool containsWithMargin(const Vec2& p, double margin) const {
    return p.x >= min_x + margin && p.x <= max_x - margin && p.y >= min_y + margin && p.y <= max_y - margin;
  }
};

struct OccupancyGrid {
  double resolution = 0.05;          // cell side (m)
  double origin_x = 0, origin_y = 0;  // lower-left corner of cell (0, 0) in the world (m)
  int width = 0, height = 0;          // cells along x and along y
  std::vector<float> occupancy;       // P(occupied) per cell, width*height; 0.5 = never observed
  double occupied_thresh = 0.65;      // p above: occupied (map_server's key of the same name)
  double free_thresh = 0.196;         // p below: free

  // A grid covering `extent` (rounded outwards to whole cells), every cell at `p`.
  static OccupancyGrid covering(const MapExtent& extent, double resolution, float p = 0.5f);

  std::size_t cellCount() const { return std::size_t(width) * std::size_t(height); }
  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  std::size_t index(int cx, int cy) const { return std::size_t(cy) * std::size_t(width) + std::size_t(cx); }
  // The cell containing world point p; false if p is outside the grid.
  bool cellOf(const Vec2& p, int& cx, int& cy) const;
  Vec2 cellCenter(int cx, int cy) const;
  CellState stateOf(float p) const;
  CellState state(int cx, int cy) const { return stateOf(occupancy[index(cx, cy)]); }
  CellState state(std::size_t i) const { return stateOf(occupancy[i]); }
  std::size_t countCells(CellState s) const;
};

// Marks occupied the cells of every region that is not occupied but enclosed by occupied cells
// (a 4-connected region of non-occupied cells that does not touch the grid's border), when the
// region is at most `max_area` m^2: the inside of a hollow table seen as its ring of legs, apron and
// top edge. A room's walls enclose the whole room, which is larger than any sensible max_area.
// Returns the number of cells filled. max_area <= 0 does nothing.
std::size_t fillEnclosedHoles(OccupancyGrid& grid, double max_area);

}  // namespace lightnav::mapping
