#include "lightnav/mapping/costmap_paths.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace lightnav::mapping {

CostmapPaths::CostmapPaths(const Costmap& costmap, const Vec2& start, const CostmapPathOptions& options)
    : costmap_(costmap), options_(options),
      cost_(costmap.cost.size(), std::numeric_limits<double>::infinity()), parent_(costmap.cost.size(), -1) {
  int sx = 0, sy = 0;
  if (!cellOf(start, sx, sy)) return;
  using Entry = std::pair<double, std::size_t>;  // ties broken by the cell index: deterministic
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  cost_[index(sx, sy)] = 0;
  open.push({0.0, index(sx, sy)});
  const double res = costmap_.resolution;
  while (!open.empty()) {
    const auto [c, i] = open.top();
    open.pop();
    if (c > cost_[i]) continue;
    const int cx = int(i % std::size_t(costmap_.width)), cy = int(i / std::size_t(costmap_.width));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = cx + dx, ny = cy + dy;
        if (!passable(nx, ny)) continue;
        // A diagonal step may not cut the corner of a blocked cell.
        if (dx != 0 && dy != 0 && (!passable(cx + dx, cy) || !passable(cx, cy + dy))) continue;
        const std::size_t j = index(nx, ny);
        const double step = (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0) * res;
        const double nc = c + step * (1.0 + options_.cost_weight * costmap_.cost[j] / 252.0);
        if (nc < cost_[j]) {
          cost_[j] = nc;
          parent_[j] = std::int32_t(i);
          open.push({nc, j});
        }
      }
  }
}

bool CostmapPaths::cellOf(const Vec2& p, int& cx, int& cy) const {
  cx = int(std::floor((p.x - costmap_.origin_x) / costmap_.resolution));
  cy = int(std::floor((p.y - costmap_.origin_y) / costmap_.resolution));
  return inside(cx, cy);
}

Vec2 CostmapPaths::cellCenter(int cx, int cy) const {
  return {costmap_.origin_x + (cx + 0.5) * costmap_.resolution, costmap_.origin_y + (cy + 0.5) * costmap_.resolution};
}

bool CostmapPaths::passable(int cx, int cy) const { return inside(cx, cy) && costmap_.at(cx, cy) < options_.max_cost; }

bool CostmapPaths::reachable(int cx, int cy) const { return inside(cx, cy) && std::isfinite(cost_[index(cx, cy)]); }

double CostmapPaths::cost(int cx, int cy) const {
  return inside(cx, cy) ? cost_[index(cx, cy)] : std::numeric_limits<double>::infinity();
}

bool CostmapPaths::lineIsPassable(const Vec2& a, const Vec2& b) const {
  const int n = std::max(1, int(std::ceil((b - a).norm() / (costmap_.resolution / 3))));
  for (int k = 0; k <= n; ++k) {
    int cx = 0, cy = 0;
    if (!cellOf(a + (b - a) * (double(k) / n), cx, cy) || !passable(cx, cy)) return false;
  }
  return true;
}

std::vector<Vec2> CostmapPaths::pathTo(int cx, int cy) const {
  if (!reachable(cx, cy)) return {};
  std::vector<Vec2> cells;
  for (std::int32_t i = std::int32_t(index(cx, cy)); i >= 0; i = parent_[std::size_t(i)])
    cells.push_back(cellCenter(int(std::size_t(i) % std::size_t(costmap_.width)), int(std::size_t(i) / std::size_t(costmap_.width))));
  std::reverse(cells.begin(), cells.end());
  // Line-of-sight shortening: from each kept corner, on along the cells while the straight segment
  // stays passable (a start cell inside an inflated band keeps its first step).
  std::vector<Vec2> out{cells.front()};
  std::size_t at = 0;
  while (at + 1 < cells.size()) {
    std::size_t next = at + 1;
    while (next + 1 < cells.size() && lineIsPassable(cells[at], cells[next + 1])) ++next;
    out.push_back(cells[next]);
    at = next;
  }
  return out;
}

}  // namespace lightnav::mapping
