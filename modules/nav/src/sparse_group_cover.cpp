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

bool insideRect(const Vec2& p, const OrientedRect& r, double slack) {
  const Vec2 d = p - r.center;
  const double c = std::cos(r.yaw), s = std::sin(r.yaw);
  return std::abs(c * d.x + s * d.y) <= r.length / 2 + slack && std::abs(-s * d.x + c * d.y) <= r.width / 2 + slack;
}

}  // namespace

CellBlockCover coverOccupiedCells(const mapping::OccupancyGrid& grid, const OrientedRect& rect, double block,
                                  const mapping::MapExtent& room, double wall_margin) {
  const double res = grid.resolution, half = res / 2;
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (const Vec2& c : rect.corners())
    lo_x = std::min(lo_x, c.x), lo_y = std::min(lo_y, c.y), hi_x = std::max(hi_x, c.x), hi_y = std::max(hi_y, c.y);
  int cx0 = 0, cy0 = 0, cx1 = 0, cy1 = 0;
  grid.cellOf({lo_x, lo_y}, cx0, cy0);
  grid.cellOf({hi_x, hi_y}, cx1, cy1);
  std::map<std::pair<long, long>, Box> blocks;  // ordered: the same cells give the same shapes in the same order
  for (int cy = std::max(0, cy0 - 1); cy <= std::min(grid.height - 1, cy1 + 1); ++cy)
    for (int cx = std::max(0, cx0 - 1); cx <= std::min(grid.width - 1, cx1 + 1); ++cx) {
      if (grid.state(cx, cy) != mapping::CellState::Occupied) continue;
      const Vec2 c = grid.cellCenter(cx, cy);
      if (c.x < room.min_x + wall_margin || c.x > room.max_x - wall_margin || c.y < room.min_y + wall_margin ||
          c.y > room.max_y - wall_margin || !insideRect(c, rect, half))
        continue;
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
