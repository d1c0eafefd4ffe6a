#include "lightnav/planning/voronoi/obstacle_grid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lightnav/common/error.h"

namespace lightnav::planning {
namespace {
constexpr int kUnlabelledObstacle = -2;
// "Within half a cell", strictly: a footprint edge on a grid line occupies the cells on its inner
// side only, whatever the rounding of the cell centres.
double occupancyRadius(double res) { return 0.5 * res * (1.0 - 1e-6); }

double footprintDistance(const MapObstacle& o, const Vec2& p) {
  return o.round ? std::max(0.0, (p - o.rect.center).norm() - o.rect.length / 2) : pointRectDistance(p, o.rect);
}
}  // namespace

ObstacleGrid::ObstacleGrid(const PlanningProblem& problem, double resolution, std::size_t max_cells)
    : res_(resolution), room_(problem.room), obstacles_(problem.obstacles) {
  const RoomBounds& b = problem.room;
  const int inner_x = int(std::ceil((b.max_x - b.min_x) / res_ - 1e-9));
  const int inner_y = int(std::ceil((b.max_y - b.min_y) / res_ - 1e-9));
  nx_ = inner_x + 2;
  ny_ = inner_y + 2;
  if (double(nx_) * double(ny_) > double(max_cells))
    throw Error("voronoi: a grid of " + std::to_string(nx_) + " x " + std::to_string(ny_) + " cells at resolution " +
                std::to_string(res_) + " m exceeds " + std::to_string(max_cells) + " cells (expected a coarser [planner.voronoi] resolution)");
  x0_ = b.min_x - res_;
  y0_ = b.min_y - res_;
  labels_.assign(std::size_t(nx_) * std::size_t(ny_), kFree);
  owner_.assign(labels_.size(), -1);
  markWalls(b);
  markObstacles(obstacles_);
  labelObstacleComponents();
  owner_ = {};
}

double ObstacleGrid::objectDistance(int label, const Vec2& p) const {
  switch (label) {
    case 0: return p.x - room_.min_x;
    case 1: return room_.max_x - p.x;
    case 2: return p.y - room_.min_y;
    case 3: return room_.max_y - p.y;
    default: break;
  }
  double d = INFINITY;
  for (int o : members_[std::size_t(label - kWallLabels)]) d = std::min(d, footprintDistance(obstacles_[std::size_t(o)], p));
  return d;
}

void ObstacleGrid::cellOf(const Vec2& p, int& ix, int& iy) const {
  ix = int(std::floor((p.x - x0_) / res_));
  iy = int(std::floor((p.y - y0_) / res_));
}

void ObstacleGrid::markWalls(const RoomBounds& b) {
  const double r = occupancyRadius(res_);
  // Only the ring and the two cells inside it can be within half a cell of a wall face (the last
  // inner row or column may overhang the room when its size is not a multiple of the resolution).
  const int band = 3;
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      const bool border_row = iy < band || iy >= ny_ - band;
      if (!border_row && ix == band) ix = std::max(band, nx_ - band);  // skip the interior of the row
      const Vec2 c = cellCenter(ix, iy);
      const double d[kWallLabels] = {c.x - b.min_x, b.max_x - c.x, c.y - b.min_y, b.max_y - c.y};
      const int nearest = int(std::min_element(d, d + kWallLabels) - d);
      if (d[nearest] < r) labels_[index(ix, iy)] = nearest;
    }
}

void ObstacleGrid::markObstacles(const std::vector<MapObstacle>& obstacles) {
  const double r = occupancyRadius(res_);
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const MapObstacle& o = obstacles[k];
    auto occupy = [&](int ix, int iy) {
      if (!inside(ix, iy) || labels_[index(ix, iy)] != kFree) return;  // walls keep their label
      labels_[index(ix, iy)] = kUnlabelledObstacle;
      owner_[index(ix, iy)] = int(k);
    };
    double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
    if (o.round) {
      const double rad = o.rect.length / 2;
      lo_x = o.rect.center.x - rad, hi_x = o.rect.center.x + rad, lo_y = o.rect.center.y - rad, hi_y = o.rect.center.y + rad;
    } else {
      for (const Vec2& c : o.rect.corners()) {
        lo_x = std::min(lo_x, c.x), hi_x = std::max(hi_x, c.x), lo_y = std::min(lo_y, c.y), hi_y = std::max(hi_y, c.y);
      }
    }
    int x0, y0, x1, y1;
    cellOf({lo_x - r, lo_y - r}, x0, y0);
    cellOf({hi_x + r, hi_y + r}, x1, y1);
    x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, nx_ - 1), y1 = std::min(y1, ny_ - 1);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix)
        if (footprintDistance(o, cellCenter(ix, iy)) < r) occupy(ix, iy);
    // A footprint smaller than a cell may miss every cell centre: it still occupies its own cell.
    int cx, cy;
    cellOf(o.rect.center, cx, cy);
    occupy(cx, cy);
  }
}

void ObstacleGrid::labelObstacleComponents() {
  std::vector<std::size_t> stack;
  std::vector<int> listed_in(obstacles_.size(), -1);  // the label a footprint was last listed under
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      if (labels_[index(ix, iy)] != kUnlabelledObstacle) continue;
      const int label = objects_++;
      members_.emplace_back();
      labels_[index(ix, iy)] = label;
      stack.assign(1, index(ix, iy));
      while (!stack.empty()) {
        const std::size_t i = stack.back();
        stack.pop_back();
        const int o = owner_[i];
        if (listed_in[std::size_t(o)] != label) {
          listed_in[std::size_t(o)] = label;
          members_.back().push_back(o);
        }
        const int cx = int(i % std::size_t(nx_)), cy = int(i / std::size_t(nx_));
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx, ny = cy + dy;
            if (!inside(nx, ny) || labels_[index(nx, ny)] != kUnlabelledObstacle) continue;
            labels_[index(nx, ny)] = label;
            stack.push_back(index(nx, ny));
          }
      }
    }
}

}  // namespace lightnav::planning
