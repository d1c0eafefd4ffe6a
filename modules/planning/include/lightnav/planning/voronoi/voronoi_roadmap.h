#pragma once
// The Voronoi baseline's path search: start and goal are connected to the skeleton of the GVD by
// their shortest free-space paths to the nearest skeleton cell, and joined by the shortest path along
// 8-connected skeleton cells (A*). Cells whose clearance is below the safe radius are not drivable
// (a start or goal inside that margin may leave or enter it, never a path through it).
#include <string>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/planning/problem.h"
#include "lightnav/planning/voronoi/voronoi_diagram.h"
#include "lightnav/planning/voronoi/voronoi_options.h"

namespace lightnav::planning {

struct RoadmapPath {
  bool found = false;
  std::string message;        // why not, when not found
  std::vector<Vec2> points;   // start ... goal (m), smoothed
  std::size_t access_start_cells = 0, skeleton_cells = 0, access_goal_cells = 0;
};

// Plans on an already built diagram (its grid must have been made from `problem`).
RoadmapPath searchRoadmap(const VoronoiDiagram& diagram, const PlanningProblem& problem, double smoothing);

// Rasterises the problem at options.resolution, builds the diagram and searches it.
RoadmapPath planVoronoiPath(const PlanningProblem& problem, const VoronoiOptions& options);

}  // namespace lightnav::planning
