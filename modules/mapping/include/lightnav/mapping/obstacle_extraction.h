#pragma once
// Obstacles of a grid as oriented rectangles: the occupied cells (walls excluded) are grouped into
// connected components after a dilation by r = round(merge_distance / (2 resolution)) cells (a disc),
// so that parts at most 2r cells apart (a table's legs and the ring of its apron and top edge) form
// one obstacle; each
// group's rectangle is the minimum-area rectangle around the corners of its own (undilated) cells.
// The output types are lightnav's common OrientedRect (and Circle, circle_cover.h): planning's
// MapObstacle wraps an OrientedRect, so the caller converts without mapping depending on planning.
#include <optional>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/common/geometry.h"
#include "lightnav/mapping/occupancy_grid.h"

namespace lightnav::mapping {

struct ObstacleExtractionOptions {
  double merge_distance = 0.10;     // (m) occupied cells about this close belong to one obstacle
  double min_obstacle_area = 0.01;  // (m^2) smaller groups of cells are dropped as noise
  double wall_margin = 0.15;        // (m) cells this close to the room's walls (or outside) are walls
  // A wall seen twice (the map's drift put a second copy inside the room) is no obstacle: a group
  // with at least 90% of its cells within wall_ghost_band of the walls, a rectangle at least
  // wall_ghost_min_length long, and either at most wall_ghost_max_width wide (a band along a wall)
  // or at most wall_ghost_max_fill of that rectangle occupied (an L along a corner) is dropped, not
  // a piece of furniture against a wall. Otherwise its enclosing circle would span the room. With a
  // room only; wall_ghost_band 0: off.
  double wall_ghost_band = 0.5;       // (m)
  double wall_ghost_min_length = 1.5; // (m)
  double wall_ghost_max_fill = 0.3;   // share of the rectangle's area
  double wall_ghost_max_width = 0.12; // (m)

  static ObstacleExtractionOptions readFrom(ConfigSection& section);
};

struct ExtractedObstacle {
  OrientedRect rect;  // length >= width, yaw in (-pi/2, pi/2]
  int cells = 0;      // occupied cells of the group
};

// Obstacles of `grid`, ordered by their lowest cell (rows from the lowest y). With `room`, cells within
// wall_margin of its walls or outside it are left out (the walls are not obstacles for the planners).
std::vector<ExtractedObstacle> extractObstacles(const OccupancyGrid& grid, const ObstacleExtractionOptions& options,
                                                const std::optional<MapExtent>& room);

}  // namespace lightnav::mapping
