#include "lightnav/planning/grid_route.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <queue>

#include "lightnav/planning/srp.h"

namespace lightnav::planning {
namespace {

// The room as a grid whose cells are classified on first use (free, blocked by a wall band or a
// circle), so a search touches only the band of cells it expands: memory is allocated zeroed by
// calloc, whose untouched pages cost nothing, and circles are looked up through a CircleIndex.
class Grid {
 public:
  explicit Grid(const GridRouteRequest& r)
      : res_(r.resolution), x0_(r.room.min_x), y0_(r.room.min_y), wall_(r.wall_margin), room_(r.room),
        index_(r.circles, std::max(1.0, 4 * r.resolution)) {
    nx_ = std::max(1, int(std::ceil((r.room.max_x - r.room.min_x) / res_)));
    ny_ = std::max(1, int(std::ceil((r.room.max_y - r.room.min_y) / res_)));
    state_.reset(static_cast<unsigned char*>(std::calloc(cells(), 1)));
  }
  std::size_t cells() const { return std::size_t(nx_) * std::size_t(ny_); }
  int cellX(double x) const { return int(std::floor((x - x0_) / res_)); }
  int cellY(double y) const { return int(std::floor((y - y0_) / res_)); }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < nx_ && y < ny_; }
  std::size_t idx(int x, int y) const { return std::size_t(y) * std::size_t(nx_) + std::size_t(x); }
  Vec2 center(int x, int y) const { return {x0_ + (x + 0.5) * res_, y0_ + (y + 0.5) * res_}; }
  bool blocked(int x, int y) const {
    if (!inside(x, y)) return true;
    unsigned char& st = state_.get()[idx(x, y)];
    if (st == kUnknown) st = classify(center(x, y)) ? kBlocked : kFree;
    return st == kBlocked;
  }
  void unblock(int x, int y) {
    if (inside(x, y)) state_.get()[idx(x, y)] = kFree;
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
  double res() const { return res_; }

 private:
  static constexpr unsigned char kUnknown = 0, kFree = 1, kBlocked = 2;
  bool classify(const Vec2& p) const {
    if (p.x < room_.min_x + wall_ || p.x > room_.max_x - wall_ || p.y < room_.min_y + wall_ || p.y > room_.max_y - wall_)
      return true;
    return index_.covers(p);
  }
  struct FreeDeleter {
    void operator()(void* p) const { std::free(p); }
  };
  double res_, x0_, y0_, wall_;
  RoomBounds room_;
  CircleIndex index_;
  int nx_ = 0, ny_ = 0;
  std::unique_ptr<unsigned char, FreeDeleter> state_;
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
  const double freeRadius = std::max(1.5 * g.res(), r.free_radius);
  freeAround(g, r.start, freeRadius);
  freeAround(g, r.goal, freeRadius);
  // Search state for the cells the search reaches only (zeroed pages from calloc cost nothing until
  // touched): cost is stored plus one so 0 means unvisited, parent plus one so 0 means none.
  const std::size_t n = g.cells();
  std::unique_ptr<double, void (*)(void*)> costPlusOne(static_cast<double*>(std::calloc(n, sizeof(double))), std::free);
  std::unique_ptr<std::int32_t, void (*)(void*)> parentPlusOne(static_cast<std::int32_t*>(std::calloc(n, sizeof(std::int32_t))), std::free);
  auto cost = [&](std::size_t k) { const double c = costPlusOne.get()[k]; return c == 0 ? INFINITY : c - 1; };
  auto octile = [&](int x, int y) {
    const double dx = std::abs(x - gx), dy = std::abs(y - gy);
    return (std::max(dx, dy) + (std::sqrt(2.0) - 1) * std::min(dx, dy)) * g.res();
  };
  using Item = std::pair<double, int>;  // f, cell
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  costPlusOne.get()[g.idx(sx, sy)] = 1;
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
    const double gc = cost(std::size_t(c));
    if (f - octile(cx, cy) > gc + 1e-9) continue;  // a stale entry
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int x = cx + dx, y = cy + dy;
        if (g.blocked(x, y)) continue;
        if (dx && dy && (g.blocked(cx + dx, cy) || g.blocked(cx, cy + dy))) continue;  // no corner cutting
        const double nc = gc + (dx && dy ? std::sqrt(2.0) : 1.0) * g.res();
        const std::size_t k = g.idx(x, y);
        if (nc < cost(k)) {
          costPlusOne.get()[k] = nc + 1;
          parentPlusOne.get()[k] = c + 1;
          open.push({nc + octile(x, y), int(k)});
        }
      }
  }
  if (!found) return std::nullopt;
  std::vector<Vec2> cells;
  for (int c = goalIdx; c >= 0; c = parentPlusOne.get()[std::size_t(c)] - 1) cells.push_back(g.center(c % g.nx(), c / g.nx()));
  std::reverse(cells.begin(), cells.end());
  cells.front() = r.start;
  cells.back() = r.goal;
  // Line-of-sight shortening: from each kept point, go on along the route while the straight line
  // stays free (linear in the route's length, unlike a search for the farthest visible point).
  std::vector<Vec2> route{cells.front()};
  std::size_t i = 0;
  while (i + 1 < cells.size()) {
    std::size_t j = i + 1;
    while (j + 1 < cells.size() && g.lineFree(cells[i], cells[j + 1])) ++j;
    route.push_back(cells[j]);
    i = j;
  }
  return route;
}

RouteCarrot::RouteCarrot(std::vector<Vec2> route) : route_(std::move(route)) {
  if (!route_.empty()) projection_ = route_.front();  // remaining() before the first carrot()
}

Vec2 RouteCarrot::carrot(const Vec2& car, double lookahead) {
  if (route_.empty()) return car;
  if (route_.size() == 1) return route_.front();
  // Advance the current segment while the car is closer to a later one (never go back).
  auto projection = [&](std::size_t s, double& t) {
    const SegmentProjection pr = projectOntoSegment(car, route_[s], route_[s + 1]);
    t = pr.t;
    return pr.distance;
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
  projection_ = p;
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

double RouteCarrot::remaining(const Vec2& car) const {
  if (route_.size() < 2) return route_.empty() ? 0.0 : (route_.front() - car).norm();
  double left = (car - projection_).norm() + (route_[segment_ + 1] - projection_).norm();
  for (std::size_t s = segment_ + 1; s + 1 < route_.size(); ++s) left += (route_[s + 1] - route_[s]).norm();
  return left;
}

}  // namespace lightnav::planning
