#include "lightnav/mapping/frontiers.h"

#include <algorithm>

namespace lightnav::mapping {
namespace {

bool isFrontierCell(const OccupancyGrid& g, int cx, int cy) {
  if (g.state(cx, cy) != CellState::Free) return false;
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int nx = cx + dx[k], ny = cy + dy[k];
    if (g.inside(nx, ny) && g.state(nx, ny) == CellState::Unknown) return true;
  }
  return false;
}

}  // namespace

std::vector<Frontier> findFrontiers(const OccupancyGrid& g, const MapExtent& area, std::size_t min_cells) {
  std::vector<char> frontier(g.cellCount(), 0);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      frontier[g.index(cx, cy)] = char(area.containsWithMargin(g.cellCenter(cx, cy), 0) && isFrontierCell(g, cx, cy));
  std::vector<Frontier> out;
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < frontier.size(); ++seed) {
    if (!frontier[seed]) continue;
    Frontier f;
    frontier[seed] = 0;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      f.cells.push_back(i);
      const int cx = int(i % std::size_t(g.width)), cy = int(i / std::size_t(g.width));
      for (int ny = cy - 1; ny <= cy + 1; ++ny)
        for (int nx = cx - 1; nx <= cx + 1; ++nx) {
          if (!g.inside(nx, ny)) continue;
          const std::size_t j = g.index(nx, ny);
          if (frontier[j]) {
            frontier[j] = 0;
            stack.push_back(j);
          }
        }
    }
    if (f.cells.size() < min_cells) continue;
    std::sort(f.cells.begin(), f.cells.end());
    Vec2 sum{0, 0};
    for (std::size_t i : f.cells) sum = sum + g.cellCenter(int(i % std::size_t(g.width)), int(i / std::size_t(g.width)));
    f.centroid = sum * (1.0 / double(f.cells.size()));
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace lightnav::mapping
