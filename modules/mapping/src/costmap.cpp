// Inflation of an occupancy grid into a costmap (costmap.h: the costmap_2d / Nav2 convention).
#include "lightnav/mapping/costmap.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace lightnav::mapping {

std::uint8_t inflationCost(double d, const CostmapOptions& o) {
  if (d <= 0) return cost::kLethal;
  if (d <= o.inscribed_radius) return cost::kInscribed;
  if (d > o.inflation_radius) return cost::kFree;
  // costmap_2d's computeCost: (INSCRIBED_INFLATED_OBSTACLE - 1) * exp(-k (d - r_inscribed)), truncated.
  return std::uint8_t((cost::kInscribed - 1) * std::exp(-o.cost_scaling_factor * (d - o.inscribed_radius)));
}

Costmap inflate(const OccupancyGrid& grid, const CostmapOptions& o) {
  Costmap c;
  c.resolution = grid.resolution;
  c.origin_x = grid.origin_x;
  c.origin_y = grid.origin_y;
  c.width = grid.width;
  c.height = grid.height;
  c.cost.assign(grid.cellCount(), cost::kFree);
  if (grid.cellCount() == 0) return c;

  // Exact Euclidean distance (in cells) from every cell's centre to the nearest occupied cell's
  // centre: OpenCV's DIST_L2 with DIST_MASK_PRECISE is Felzenszwalb and Huttenlocher's exact transform.
  cv::Mat notOccupied(grid.height, grid.width, CV_8U);
  bool anyOccupied = false;
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx) {
      const bool occ = grid.state(cx, cy) == CellState::Occupied;
      anyOccupied = anyOccupied || occ;
      notOccupied.at<std::uint8_t>(cy, cx) = occ ? 0 : 255;
    }
  cv::Mat dist;
  if (anyOccupied) cv::distanceTransform(notOccupied, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);

  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx) {
      const std::size_t i = grid.index(cx, cy);
      const std::uint8_t inflated =
          anyOccupied ? inflationCost(double(dist.at<float>(cy, cx)) * grid.resolution, o) : cost::kFree;
      // Nav2's inflation layer without inflate_unknown: an unknown cell keeps "no information"
      // unless it lies within the inscribed radius.
      if (o.track_unknown && grid.state(i) == CellState::Unknown && inflated < cost::kInscribed)
        c.cost[i] = cost::kNoInformation;
      else
        c.cost[i] = inflated;
    }
  return c;
}

}  // namespace lightnav::mapping
