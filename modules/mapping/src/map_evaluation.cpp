#include "lightnav/mapping/map_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lightnav::mapping {
namespace {

// Flood fill of the free floor from the start cell (MapEvaluation::coverage).
void measureCoverage(const OccupancyGrid& g, const world::Scenario& s, const std::vector<OrientedRect>& footprints,
                     double hx, double hy, MapEvaluation& e) {
  const auto floor = [&](int cx, int cy) {
    if (!g.inside(cx, cy)) return false;
    const Vec2 c = g.cellCenter(cx, cy);
    if (std::abs(c.x) >= hx || std::abs(c.y) >= hy) return false;
    return std::none_of(footprints.begin(), footprints.end(), [&](const OrientedRect& r) { return rectContains(r, c); });
  };
  int sx = 0, sy = 0;
  if (!g.cellOf(s.car.start.position(), sx, sy) || !floor(sx, sy)) return;
  std::vector<char> seen(g.cellCount(), 0);
  std::vector<std::pair<int, int>> todo{{sx, sy}};
  seen[g.index(sx, sy)] = 1;
  while (!todo.empty()) {
    const auto [cx, cy] = todo.back();
    todo.pop_back();
    ++e.free_cells;
    e.observed_free_cells += g.state(cx, cy) != CellState::Unknown;
    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int nx = cx + dx, ny = cy + dy;
      if (!floor(nx, ny) || seen[g.index(nx, ny)]) continue;
      seen[g.index(nx, ny)] = 1;
      todo.push_back({nx, ny});
    }
  }
  e.coverage = e.free_cells > 0 ? double(e.observed_free_cells) / double(e.free_cells) : 0.0;
}

}  // namespace

MapEvaluation evaluateMap(const OccupancyGrid& g, const std::vector<ExtractedObstacle>& found,
                          const world::Scenario& s, double wall_margin) {
  MapEvaluation e;
  std::vector<OrientedRect> footprints;
  for (const world::Obstacle& o : s.obstacles)
    if (!o.isMoving()) footprints.push_back(o.footprintAt(0));
  const double hx = s.room.size_x / 2 - wall_margin, hy = s.room.size_y / 2 - wall_margin;
  std::size_t inter = 0, uni = 0;
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const Vec2 c = g.cellCenter(cx, cy);
      if (std::abs(c.x) >= hx || std::abs(c.y) >= hy) continue;
      const bool t = std::any_of(footprints.begin(), footprints.end(), [&](const OrientedRect& r) { return rectContains(r, c); });
      const bool o = g.state(cx, cy) == CellState::Occupied;
      inter += t && o;
      uni += t || o;
      e.truth_cells += t;
      e.mapped_cells += o;
    }
  e.occupied_iou = uni > 0 ? double(inter) / double(uni) : 0.0;
  measureCoverage(g, s, footprints, hx, hy, e);
  for (const world::Obstacle& o : s.obstacles) {
    if (o.isMoving()) continue;
    ObstacleMatch m;
    m.name = o.name;
    const auto best = std::min_element(found.begin(), found.end(), [&](const auto& a, const auto& b) {
      return (a.rect.center - o.center).norm() < (b.rect.center - o.center).norm();
    });
    if (best == found.end()) {
      m.centre_error_m = m.size_error_m = std::numeric_limits<double>::infinity();
    } else {
      m.centre_error_m = (best->rect.center - o.center).norm();
      m.size_error_m = std::max(std::abs(best->rect.length - std::max(o.length, o.width)),
                                std::abs(best->rect.width - std::min(o.length, o.width)));
    }
    e.max_centre_error_m = std::max(e.max_centre_error_m, m.centre_error_m);
    e.max_size_error_m = std::max(e.max_size_error_m, m.size_error_m);
    e.obstacles.push_back(m);
  }
  return e;
}

}  // namespace lightnav::mapping
