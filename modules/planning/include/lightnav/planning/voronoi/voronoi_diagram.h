#pragma once
// The generalised Voronoi diagram (GVD) of an ObstacleGrid: for every cell the Euclidean distance to
// the nearest occupied cell and that cell's object label (an exact labelled distance transform, what
// a brushfire computes), and the skeleton: free cells where the nearest object changes, i.e. cells
// (within one cell) equidistant from two different objects.
#include <vector>

#include "lightnav/planning/voronoi/obstacle_grid.h"

namespace lightnav::planning {

class VoronoiDiagram {
 public:
  // Keeps a reference to `grid`, which must outlive the diagram.
  explicit VoronoiDiagram(const ObstacleGrid& grid);

  const ObstacleGrid& grid() const { return grid_; }
  // Distance from the cell centre to the nearest occupied cell centre (m); 0 on occupied cells.
  double distance(std::size_t i) const { return distance_[i]; }
  // A lower bound on the true clearance of the cell centre to obstacles and walls: distance - res/2.
  double clearance(std::size_t i) const { return distance_[i] - 0.5 * grid_.resolution(); }
  int nearestLabel(std::size_t i) const { return grid_.label(site_[i]); }
  std::size_t nearestSite(std::size_t i) const { return site_[i]; }  // index of the nearest occupied cell
  bool skeleton(std::size_t i) const { return skeleton_[i] != 0; }
  std::size_t skeletonCellCount() const;

 private:
  void computeDistanceTransform();
  void extractSkeleton();
  const ObstacleGrid& grid_;
  std::vector<double> distance_;
  std::vector<std::size_t> site_;
  std::vector<char> skeleton_;
};

}  // namespace lightnav::planning
