// Occupied cells into oriented rectangles (obstacle_extraction.h).
#include "lightnav/mapping/obstacle_extraction.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace lightnav::mapping {

namespace {

// OpenCV's rotated rectangle as lightnav's: length along yaw is the longer side, yaw in (-pi/2, pi/2].
OrientedRect toOrientedRect(const cv::RotatedRect& r) {
  OrientedRect out;
  out.center = {r.center.x, r.center.y};
  const bool wide = r.size.width >= r.size.height;
  out.length = wide ? r.size.width : r.size.height;
  out.width = wide ? r.size.height : r.size.width;
  double yaw = deg2rad(r.angle) + (wide ? 0.0 : kPi / 2);
  while (yaw > kPi / 2) yaw -= kPi;
  while (yaw <= -kPi / 2) yaw += kPi;
  out.yaw = yaw;
  return out;
}

}  // namespace

std::vector<ExtractedObstacle> extractObstacles(const OccupancyGrid& grid, const ObstacleExtractionOptions& o,
                                                const std::optional<MapExtent>& room) {
  if (grid.cellCount() == 0) return {};
  cv::Mat occupied(grid.height, grid.width, CV_8U, cv::Scalar(0));
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx) {
      if (grid.state(cx, cy) != CellState::Occupied) continue;
      if (room && !room->containsWithMargin(grid.cellCenter(cx, cy), o.wall_margin)) continue;
      occupied.at<std::uint8_t>(cy, cx) = 255;
    }

  // Group: components of the occupied cells grown by half the merge distance (a disc), so two parts
  // closer than merge_distance touch. The rectangles are then taken on the cells themselves.
  cv::Mat grouped;
  const int radius = int(std::lround(0.5 * o.merge_distance / grid.resolution));
  if (radius > 0)
    cv::dilate(occupied, grouped, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1)));
  else
    grouped = occupied;
  cv::Mat labels;
  const int n = cv::connectedComponents(grouped, labels, 8, CV_32S);

  std::vector<std::vector<cv::Point2f>> corners(std::size_t(std::max(n, 1)));
  std::vector<int> cells(std::size_t(std::max(n, 1)), 0), nearWall(std::size_t(std::max(n, 1)), 0);
  const float res = float(grid.resolution);
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx) {
      if (!occupied.at<std::uint8_t>(cy, cx)) continue;
      const int l = labels.at<int>(cy, cx);
      const float x0 = float(grid.origin_x) + cx * res, y0 = float(grid.origin_y) + cy * res;
      auto& pts = corners[std::size_t(l)];
      pts.insert(pts.end(), {{x0, y0}, {x0 + res, y0}, {x0, y0 + res}, {x0 + res, y0 + res}});
      ++cells[std::size_t(l)];
      if (room && o.wall_ghost_band > 0 && !room->containsWithMargin(grid.cellCenter(cx, cy), o.wall_ghost_band))
        ++nearWall[std::size_t(l)];
    }

  std::vector<ExtractedObstacle> out;
  const double cellArea = grid.resolution * grid.resolution;
  for (int l = 1; l < n; ++l) {
    if (cells[std::size_t(l)] == 0 || cells[std::size_t(l)] * cellArea < o.min_obstacle_area) continue;
    const OrientedRect rect = toOrientedRect(cv::minAreaRect(corners[std::size_t(l)]));
    const double fill = cells[std::size_t(l)] * cellArea / std::max(rect.length * rect.width, cellArea);
    const bool wallGhost = nearWall[std::size_t(l)] >= 0.9 * cells[std::size_t(l)] && rect.length >= o.wall_ghost_min_length &&
                           (rect.width <= o.wall_ghost_max_width || fill <= o.wall_ghost_max_fill);
    if (wallGhost) continue;
    out.push_back({rect, cells[std::size_t(l)]});
  }
  return out;
}

}  // namespace lightnav::mapping
