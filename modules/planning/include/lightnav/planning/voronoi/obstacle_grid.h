#pragma once
// The map rasterised for the Voronoi baseline: a grid over the room plus a one-cell ring outside it.
// A cell is occupied when its centre is within half a cell of an obstacle footprint or outside the
// room's inner wall faces, so every occupied cell centre is within res/2 of real geometry (the
// distances derived from the grid are then true distances minus at most res/2).
// Each occupied cell carries the label of the object it belongs to: 0..3 for the walls (left, right,
// bottom, top), then one label per 8-connected component of obstacle cells (touching or
// overlapping footprints are one object). The grid keeps the footprints behind each label, so exact
// distances to an object are available where the grid's are too coarse.
#include <cstddef>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/planning/problem.h"

namespace lightnav::planning {

class ObstacleGrid {
 public:
  static constexpr int kFree = -1;
  static constexpr int kWallLabels = 4;

  // Throws lightnav::Error if the grid would exceed `max_cells` cells.
  ObstacleGrid(const PlanningProblem& problem, double resolution, std::size_t max_cells = 50'000'000);

  int width() const { return nx_; }
  int height() const { return ny_; }
  double resolution() const { return res_; }
  std::size_t index(int ix, int iy) const { return std::size_t(iy) * std::size_t(nx_) + std::size_t(ix); }
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < nx_ && iy < ny_; }
  Vec2 cellCenter(int ix, int iy) const { return {x0_ + (ix + 0.5) * res_, y0_ + (iy + 0.5) * res_}; }
  // The cell containing p (may be outside the grid: check with inside()).
  void cellOf(const Vec2& p, int& ix, int& iy) const;

  int label(std::size_t i) const { return labels_[i]; }  // kFree or the object label
  bool occupied(std::size_t i) const { return labels_[i] != kFree; }
  int objectCount() const { return objects_; }           // walls + obstacle components
  // Exact distance from p to object `label` (its wall's inner face, or its nearest footprint; 0 inside).
  double objectDistance(int label, const Vec2& p) const;

 private:
  void markWalls(const RoomBounds& room);
  void markObstacles(const std::vector<MapObstacle>& obstacles);
  void labelObstacleComponents();
  double res_ = 0.05, x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0, objects_ = kWallLabels;
  std::vector<int> labels_;
  RoomBounds room_;
  std::vector<MapObstacle> obstacles_;
  std::vector<int> owner_;                  // the footprint that occupied each obstacle cell
  std::vector<std::vector<int>> members_;   // footprints of each obstacle label (index label - kWallLabels)
};

}  // namespace lightnav::planning
