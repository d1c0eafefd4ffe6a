#pragma once
// A static costmap by the costmap_2d / Nav2 inflation convention, over the cells of an occupancy
// grid: 254 lethal (occupied cells), 253 inscribed (distance d to the nearest occupied cell centre
// <= inscribed_radius), 252 * exp(-cost_scaling_factor * (d - inscribed_radius)) truncated to an
// integer for inscribed_radius < d <= inflation_radius, 0 beyond, 255 no information for unknown
// cells (track_unknown; an unknown cell within the inscribed radius takes the inscribed/lethal cost,
// as Nav2's inflation layer does without inflate_unknown). d is an exact Euclidean distance transform.
#include <cstdint>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/mapping/occupancy_grid.h"

namespace lightnav::mapping {

namespace cost {
constexpr std::uint8_t kFree = 0;
constexpr std::uint8_t kInscribed = 253;
constexpr std::uint8_t kLethal = 254;
constexpr std::uint8_t kNoInformation = 255;
}  // namespace cost

struct CostmapOptions {
  double inscribed_radius = 0.25;    // (m) the car as a disc: the paper's r_s
  double inflation_radius = 0.55;    // (m) costs fall to 0 beyond (Nav2's default)
  double cost_scaling_factor = 3.0;  // (1/m) k of the exponential decay (Nav2's default)
  bool track_unknown = true;         // unknown cells: 255 (else they count as free)

  static CostmapOptions readFrom(ConfigSection& section);
};

struct Costmap {
  double resolution = 0.05;
  double origin_x = 0, origin_y = 0;
  int width = 0, height = 0;
  std::vector<std::uint8_t> cost;  // width*height, rows from the lowest y, as OccupancyGrid

  std::uint8_t at(int cx, int cy) const { return cost[std::size_t(cy) * std::size_t(width) + std::size_t(cx)]; }
};

// The cost of a cell at distance d (m) from the nearest occupied cell, by the formula above.
std::uint8_t inflationCost(double d, const CostmapOptions& options);

Costmap inflate(const OccupancyGrid& grid, const CostmapOptions& options);

}  // namespace lightnav::mapping
