#include "lightnav/planning/srp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lightnav::planning {

Circle enclosingCircle(const MapObstacle& o) {
  const double r = o.round ? o.rect.length / 2 : halfDiagonal(o.rect.length, o.rect.width);
  return {o.rect.center, r};
}

std::vector<Circle> srpCircles(const std::vector<MapObstacle>& obstacles, double safe_radius) {
  std::vector<Circle> out;
  out.reserve(obstacles.size());
  for (const auto& o : obstacles) {
    Circle c = enclosingCircle(o);
    c.radius += safe_radius;
    out.push_back(c);
  }
  return out;
}

double minSrpBarrier(const std::vector<Circle>& circles, const Vec2& p) {
  double h = std::numeric_limits<double>::infinity();
  for (const auto& c : circles) h = std::min(h, srpBarrier(c, p));
  return h;
}

bool standsClear(const Vec2& q, const PlanningProblem& problem, const std::vector<Circle>& srp, double margin) {
  const double r = problem.vehicle.safe_radius + margin;
  const RoomBounds& room = problem.room;
  if (q.x < room.min_x + r || q.x > room.max_x - r || q.y < room.min_y + r || q.y > room.max_y - r) return false;
  return std::none_of(srp.begin(), srp.end(), [&](const Circle& c) { return (q - c.center).norm() < c.radius + margin; });
}

CircleIndex::CircleIndex(std::vector<Circle> circles, double cell_size)
    : circles_(std::move(circles)), cell_(cell_size) {
  if (circles_.empty()) return;
  double minx = INFINITY, miny = INFINITY, maxx = -INFINITY, maxy = -INFINITY;
  for (const auto& c : circles_) {
    minx = std::min(minx, c.center.x);
    miny = std::min(miny, c.center.y);
    maxx = std::max(maxx, c.center.x);
    maxy = std::max(maxy, c.center.y);
    max_radius_ = std::max(max_radius_, c.radius);
  }
  ox_ = minx;
  oy_ = miny;
  nx_ = int((maxx - minx) / cell_) + 1;
  ny_ = int((maxy - miny) / cell_) + 1;
  cells_.assign(std::size_t(nx_) * std::size_t(ny_), {});
  for (std::size_t i = 0; i < circles_.size(); ++i) {
    const int cx = int((circles_[i].center.x - ox_) / cell_), cy = int((circles_[i].center.y - oy_) / cell_);
    cells_[std::size_t(cy) * std::size_t(nx_) + std::size_t(cx)].push_back(int(i));
  }
}

bool CircleIndex::covers(const Vec2& p) const {
  if (circles_.empty()) return false;
  const int x0 = std::max(0, int(std::floor((p.x - max_radius_ - ox_) / cell_)));
  const int x1 = std::min(nx_ - 1, int(std::floor((p.x + max_radius_ - ox_) / cell_)));
  const int y0 = std::max(0, int(std::floor((p.y - max_radius_ - oy_) / cell_)));
  const int y1 = std::min(ny_ - 1, int(std::floor((p.y + max_radius_ - oy_) / cell_)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      for (int i : cells_[std::size_t(y) * std::size_t(nx_) + std::size_t(x)]) {
        const Circle& c = circles_[std::size_t(i)];
        const Vec2 d = p - c.center;
        if (d.dot(d) < c.radius * c.radius) return true;
      }
  return false;
}

void CircleIndex::near(const Vec2& p, double range, std::vector<int>& out) const {
  out.clear();
  if (circles_.empty()) return;
  const double reach = range + max_radius_;
  const int x0 = std::max(0, int(std::floor((p.x - reach - ox_) / cell_)));
  const int x1 = std::min(nx_ - 1, int(std::floor((p.x + reach - ox_) / cell_)));
  const int y0 = std::max(0, int(std::floor((p.y - reach - oy_) / cell_)));
  const int y1 = std::min(ny_ - 1, int(std::floor((p.y + reach - oy_) / cell_)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      for (int i : cells_[std::size_t(y) * std::size_t(nx_) + std::size_t(x)]) {
        const Circle& c = circles_[std::size_t(i)];
        if ((p - c.center).norm() - c.radius <= range) out.push_back(i);
      }
  std::sort(out.begin(), out.end());  // a fixed order keeps the QP, and so the output, reproducible
}

}  // namespace lightnav::planning
