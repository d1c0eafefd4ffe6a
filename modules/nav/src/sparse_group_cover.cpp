#include "sparse_group_cover.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace lightnav::nav {
namespace {

struct Box {
  double min_x = 1e300, min_y = 1e300, max_x = -1e300, max_y = -1e300;
  void add(double x0, double y0, double x1, double y1) {
    min_x = std::min(min_x, x0), min_y = std::min(min_y, y0), max_x = std::max(max_x, x1), max_y = std::max(max_y, y1);
  }
};

}  // namespace

CellBlockCover coverOccupiedCells(const mapping::OccupancyGrid& grid, const OrientedRect& rect, double block,
                                  const mapping::MapExtent& room, double wall_margin) {
  const double res = grid.resolution, half = res / 2;
  Box bounds;  // of the rectangle's corners: the cells to look at
  for (const Vec2& c : rect.corners()) bounds.add(c.x, c.y, c.x, c.y);
  // Cell columns and rows of that box, one more on each side, clamped to the grid (cellOf would
  // refuse a corner just outside it, and a rotated rectangle's corner can be).
  const auto column = [&](double x) { return int(std::floor((x - grid.origin_x) / res)); };
  const auto row = [&](double y) { return int(std::floor((y - grid.origin_y) / res)); };
  const int cx0 = std::max(0, column(bounds.min_x) - 1), cx1 = std::min(grid.width - 1, column(bounds.max_x) + 1);
  const int cy0 = std::max(0, row(bounds.min_y) - 1), cy1 = std::min(grid.height - 1, row(bounds.max_y) + 1);
  std::map<std::pair<long, long>, Box> blocks;  // ordered: the same cells give the same shapes in the same order
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx) {
      if (grid.state(cx, cy) != mapping::CellState::Occupied) continue;
      const Vec2 c = grid.cellCenter(cx, cy);
      if (!room.containsWithMargin(c, wall_margin) || pointRectDistance(c, rect) > half) continue;
      const long bx = long(std::floor((c.x - grid.origin_x) / block)), by = long(std::floor((c.y - grid.origin_y) / block));
      blocks[{bx, by}].add(c.x - half, c.y - half, c.x + half, c.y + half);
    }
  CellBlockCover out;
  for (const auto& [key, b] : blocks) {
    const double dx = b.max_x - b.min_x, dy = b.max_y - b.min_y;
    const Vec2 centre{(b.min_x + b.max_x) / 2, (b.min_y + b.max_y) / 2};
    OrientedRect part;
    part.center = centre;
    part.length = std::max(dx, dy);
    part.width = std::min(dx, dy);
    part.yaw = dx >= dy ? 0.0 : kPi / 2;
    out.parts.push_back(part);
    out.circles.push_back({centre, 0.5 * std::hypot(dx, dy)});
  }
  return out;
}

}  // namespace lightnav::nav
