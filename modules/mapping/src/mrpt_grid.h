#pragma once
// Conversions between the OccupancyGrid value type and MRPT's COccupancyGridMap2D (whose cells hold
// the free-ness 1 - P(occupied) as 8-bit log-odds). Private to the mapping module.
#include <mrpt/maps/COccupancyGridMap2D.h>

#include "lightnav/mapping/occupancy_grid.h"

namespace lightnav::mapping {

// Sizes `map` to the grid's cells and sets every cell. Throws std::logic_error if MRPT's rounding of
// the bounds gives other cells (the grid's origin must be a multiple of its resolution).
void copyToMrpt(const OccupancyGrid& grid, mrpt::maps::COccupancyGridMap2D& map);

// The grid of `map`'s cells with the given thresholds.
OccupancyGrid copyFromMrpt(const mrpt::maps::COccupancyGridMap2D& map, double occupied_thresh = 0.65,
                           double free_thresh = 0.196);

}  // namespace lightnav::mapping
