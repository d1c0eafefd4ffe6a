// Filling the regions enclosed by occupied cells (OccupancyGrid's fillEnclosedHoles).
#include <opencv2/imgproc.hpp>

#include "lightnav/mapping/occupancy_grid.h"

namespace lightnav::mapping {

std::size_t fillEnclosedHoles(OccupancyGrid& grid, double max_area) {
  if (max_area <= 0 || grid.cellCount() == 0) return 0;
  cv::Mat open(grid.height, grid.width, CV_8U);
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx)
      open.at<std::uint8_t>(cy, cx) = grid.state(cx, cy) == CellState::Occupied ? 0 : 255;
  // 4-connected regions: a diagonal step between two occupied cells closes a ring.
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(open, labels, stats, centroids, 4, CV_32S);
  const double cellArea = grid.resolution * grid.resolution;
  std::vector<char> fill(std::size_t(n), 0);
  for (int l = 1; l < n; ++l) {
    const int x = stats.at<int>(l, cv::CC_STAT_LEFT), y = stats.at<int>(l, cv::CC_STAT_TOP);
    const int w = stats.at<int>(l, cv::CC_STAT_WIDTH), h = stats.at<int>(l, cv::CC_STAT_HEIGHT);
    const bool touchesBorder = x == 0 || y == 0 || x + w == grid.width || y + h == grid.height;
    fill[std::size_t(l)] = !touchesBorder && stats.at<int>(l, cv::CC_STAT_AREA) * cellArea <= max_area;
  }
  std::size_t filled = 0;
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx) {
      const int l = labels.at<int>(cy, cx);
      if (l > 0 && fill[std::size_t(l)]) {
        grid.occupancy[grid.index(cx, cy)] = 1.0f;
        ++filled;
      }
    }
  return filled;
}

}  // namespace lightnav::mapping
