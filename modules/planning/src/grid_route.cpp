#include "lightnav/planning/grid_route.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace lightnav::planning {
namespace {

class Grid {
 public:
  Grid(const GridRouteRequest& r) : res_(r.resolution), x0_(r.room.min_x), y0_(r.room.min_y) {
    nx_ = std::max(1, int(std::ceil((r.room.max_x - r.room.min_x) / res_)));
    ny_ = std::max(1, int(std::ceil((r.room.max_y - r.room.min_y) / res_)));
    blocked_.assign(std::size_t(nx_) * std::size_t(ny_), 0);
    const int wall = int(std::ceil(r.wall_margin / res_));
    for (int y = 0; y < ny_; ++y)
      for (int x = 0; x < nx_; ++x)
        if (x < wall || y < wall || x >= nx_ - wall || y >= ny_ - wall) blocked_[idx(x, y)] = 1;
    for (const auto& c : r.circles) {
      const int xa = std::max(0, cellX(c.center.x - c.radius)), xb = std::min(nx_ - 1, cellX(c.center.x + c.radius));
      const int ya = std::max(0, cellY(c.center.y - c.radius)), yb = std::min(ny_ - 1, cellY(c.center.y + c.radius));
      for (int y = ya; y <= yb; ++y)
        for (int x = xa; x <= xb; ++x)
          if ((center(x, y) - c.center).norm() < c.radius) blocked_[idx(x, y)] = 1;
    }
  }
  int cellX(double x) const { return int(std::floor((x - x0_) / res_)); }
  int cellY(double y) const { return int(std::floor((y - y0_) / res_)); }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < nx_ && y < ny_; }
  std::size_t idx(int x, int y) const { return std::size_t(y) * std::size_t(nx_) + std::size_t(x); }
  Vec2 center(int x, int y) const { return {x0_ + (x + 0.5) * res_, y0_ + (y + 0.5) * res_}; }
  bool blocked(int x, int y) const { return !inside(x, y) || blocked_[idx(x, y)]; }
  void unblock(int x, int y) {
    if (inside(x, y)) blocked_[idx(x, y)] = 0;
  }
  // True if the straight segment a-b crosses no blocked cell (sampled at a third of a cell).
  bool lineFree(const Vec2& a, const Vec2& b) const {
    const int n = std::max(1, int(std::ceil((b - a).norm() / (res_ / 3))));
    for (int i = 0; i <= n; ++i) {
      const Vec2 p = a + (b - a) * (double(i) / n);
      if (blocked(cellX(p.x), cellY(p.y))) return false;
    }
    return true;
  }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double res() const { return res_; }

 private:
  double res_, x0_, y0_;
  int nx_ = 0, ny_ = 0;
  std::vector<unsigned char> blocked_;
};

// Frees the cells within `radius` of p, so a start or goal just inside a grown circle can still leave it.
void freeAround(Grid& g, const Vec2& p, double radius) {
  const int r = int(std::ceil(radius / g.res()));
  const int cx = g.cellX(p.x), cy = g.cellY(p.y);
  for (int y = cy - r; y <= cy + r; ++y)
    for (int x = cx - r; x <= cx + r; ++x)
      if ((g.center(x, y) - p).norm() <= radius) g.unblock(x, y);
}

}  // namespace

std::optional<std::vector<Vec2>> gridRoute(const GridRouteRequest& r) {
  Grid g(r);
  const int sx = g.cellX(r.start.x), sy = g.cellY(r.start.y), gx = g.cellX(r.goal.x), gy = g.cellY(r.goal.y);
  if (!g.inside(sx, sy) || !g.inside(gx, gy)) return std::nullopt;
  freeAround(g, r.start, 1.5 * g.res());
  freeAround(g, r.goal, 1.5 * g.res());
  const std::size_t n = std::size_t(g.nx()) * std::size_t(g.ny());
  std::vector<double> cost(n, INFINITY);
  std::vector<int> parent(n, -1);
  auto octile = [&](int x, int y) {
    const double dx = std::abs(x - gx), dy = std::abs(y - gy);
    return (std::max(dx, dy) + (std::sqrt(2.0) - 1) * std::min(dx, dy)) * g.res();
  };
  using Item = std::pair<double, int>;  // f, cell
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  cost[g.idx(sx, sy)] = 0;
  open.push({octile(sx, sy), int(g.idx(sx, sy))});
  const int goalIdx = int(g.idx(gx, gy));
  bool found = false;
  while (!open.empty()) {
    const auto [f, c] = open.top();
    open.pop();
    if (c == goalIdx) {
      found = true;
      break;
    }
    const int cx = c % g.nx(), cy = c / g.nx();
    const double gc = cost[std::size_t(c)];
    if (f - octile(cx, cy) > gc + 1e-9) continue;  // a stale entry
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int x = cx + dx, y = cy + dy;
        if (g.blocked(x, y)) continue;
        if (dx && dy && (g.blocked(cx + dx, cy) || g.blocked(cx, cy + dy))) continue;  // no corner cutting
        const double nc = gc + (dx && dy ? std::sqrt(2.0) : 1.0) * g.res();
        const std::size_t k = g.idx(x, y);
        if (nc < cost[k]) {
          cost[k] = nc;
          parent[k] = c;
          open.push({nc + octile(x, y), int(k)});
        }
      }
  }
  if (!found) return std::nullopt;
  std::vector<Vec2> cells;
  for (int c = goalIdx; c >= 0; c = parent[std::size_t(c)]) cells.push_back(g.center(c % g.nx(), c / g.nx()));
  std::reverse(cells.begin(), cells.end());
  cells.front() = r.start;
  cells.back() = r.goal;
  // Line-of-sight shortening: from each kept point jump to the farthest visible one.
  std::vector<Vec2> route{cells.front()};
  std::size_t i = 0;
  while (i + 1 < cells.size()) {
    std::size_t j = i + 1;
    for (std::size_t k = cells.size() - 1; k > i + 1; --k)
      if (g.lineFree(cells[i], cells[k])) {
        j = k;
        break;
      }
    route.push_back(cells[j]);
    i = j;
  }
  return route;
}

RouteCarrot::RouteCarrot(std::vector<Vec2> route) : route_(std::move(route)) {}

Vec2 RouteCarrot::carrot(const Vec2& car, double lookahead) {
  if (route_.empty()) return car;
  if (route_.size() == 1) return route_.front();
  // Advance the current segment while the car is closer to a later one (never go back).
  auto projection = [&](std::size_t s, double& t) {
    const Vec2 a = route_[s], b = route_[s + 1], ab = b - a;
    const double len2 = ab.dot(ab);
    t = len2 > 0 ? std::clamp((car - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (car - (a + ab * t)).norm();
  };
  double t = 0;
  double best = projection(segment_, t);
  for (std::size_t s = segment_ + 1; s + 1 < route_.size() && s <= segment_ + 3; ++s) {
    double ts = 0;
    const double d = projection(s, ts);
    if (d < best) {
      best = d;
      segment_ = s;
    }
  }
  projection(segment_, t);
  // Walk `lookahead` metres along the route from the projection.
  Vec2 p = route_[segment_] + (route_[segment_ + 1] - route_[segment_]) * t;
  double left = lookahead;
  for (std::size_t s = segment_; s + 1 < route_.size(); ++s) {
    const Vec2 end = route_[s + 1];
    const double d = (end - p).norm();
    if (d >= left) return p + (end - p) * (left / d);
    left -= d;
    p = end;
  }
  return route_.back();
}

}  // namespace lightnav::planning
