#include "lightnav/planning/voronoi/voronoi_roadmap.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace lightnav::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kNoComponent = -1;
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// Shortest paths on the 8-connected cell graph; distances and parents live in grid-sized arrays
// reused between searches (only the touched entries are reset).
class CellSearch {
 public:
  CellSearch(const VoronoiDiagram& d, double safe_radius) : d_(d), g_(d.grid()), safe_radius_(safe_radius) {
    const std::size_t n = std::size_t(g_.width()) * std::size_t(g_.height());
    dist_.assign(n, kInf);
    parent_.assign(n, kNone);
  }

  bool drivable(std::size_t i) const { return !g_.occupied(i) && d_.clearance(i) >= safe_radius_; }

  // Dijkstra through free cells from `from` until a cell satisfying `is_target` is settled (kNone
  // if none is reachable). Non-drivable cells may be left but never entered from drivable ones.
  std::size_t nearest(std::size_t from, const std::function<bool(std::size_t)>& is_target) {
    reset();
    return run(from, kNone, is_target, [&](std::size_t a, std::size_t b) {
      return !g_.occupied(b) && (drivable(b) || !drivable(a));
    });
  }

  // A* from `from` to `to` through cells accepted by `allowed`.
  bool shortest(std::size_t from, std::size_t to, const std::function<bool(std::size_t)>& allowed) {
    reset();
    return run(from, to, [&](std::size_t i) { return i == to; },
               [&](std::size_t, std::size_t b) { return allowed(b); }) == to;
  }

  // Cells from the search's origin to `cell`, origin first.
  std::vector<std::size_t> pathTo(std::size_t cell) const {
    std::vector<std::size_t> out;
    for (std::size_t c = cell; c != kNone; c = parent_[c]) out.push_back(c);
    return {out.rbegin(), out.rend()};
  }

 private:
  void reset() {
    for (std::size_t i : touched_) dist_[i] = kInf, parent_[i] = kNone;
    touched_.clear();
  }

  double heuristic(std::size_t a, std::size_t to) const {
    if (to == kNone) return 0;
    const std::size_t nx = std::size_t(g_.width());
    return std::hypot(double(a % nx) - double(to % nx), double(a / nx) - double(to / nx));
  }

  template <class Target, class Step>
  std::size_t run(std::size_t from, std::size_t to, const Target& is_target, const Step& may_step) {
    using Item = std::pair<double, std::size_t>;  // (cost + heuristic, cell): ties break by index
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    dist_[from] = 0;
    touched_.push_back(from);
    open.push({heuristic(from, to), from});
    const int nx = g_.width();
    while (!open.empty()) {
      const auto [key, i] = open.top();
      open.pop();
      if (key > dist_[i] + heuristic(i, to) + 1e-12) continue;  // stale entry
      if (is_target(i)) return i;
      const int cx = int(i % std::size_t(nx)), cy = int(i / std::size_t(nx));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy) continue;
          const int x = cx + dx, y = cy + dy;
          if (!g_.inside(x, y)) continue;
          const std::size_t j = g_.index(x, y);
          if (!may_step(i, j)) continue;
          // A diagonal step must not squeeze between two occupied cells.
          if (dx && dy && (g_.occupied(g_.index(cx + dx, cy)) || g_.occupied(g_.index(cx, cy + dy)))) continue;
          const double nd = dist_[i] + ((dx && dy) ? std::sqrt(2.0) : 1.0);
          if (nd + 1e-12 < dist_[j]) {
            if (dist_[j] == kInf) touched_.push_back(j);
            dist_[j] = nd;
            parent_[j] = i;
            open.push({nd + heuristic(j, to), j});
          }
        }
    }
    return kNone;
  }

  const VoronoiDiagram& d_;
  const ObstacleGrid& g_;
  double safe_radius_;
  std::vector<double> dist_;
  std::vector<std::size_t> parent_, touched_;
};

// 8-connected components of the drivable skeleton cells.
std::vector<int> skeletonComponents(const VoronoiDiagram& d, const CellSearch& search) {
  const ObstacleGrid& g = d.grid();
  const std::size_t n = std::size_t(g.width()) * std::size_t(g.height());
  std::vector<int> comp(n, kNoComponent);
  std::vector<std::size_t> stack;
  int next = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (comp[s] != kNoComponent || !d.skeleton(s) || !search.drivable(s)) continue;
    comp[s] = next;
    stack.assign(1, s);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const int cx = int(i % std::size_t(g.width())), cy = int(i / std::size_t(g.width()));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!g.inside(cx + dx, cy + dy)) continue;
          const std::size_t j = g.index(cx + dx, cy + dy);
          if (comp[j] != kNoComponent || !d.skeleton(j) || !search.drivable(j)) continue;
          comp[j] = next;
          stack.push_back(j);
        }
    }
    ++next;
  }
  return comp;
}

// Moving average over `half` points each side (fewer near the ends, which stay fixed); a smoothed
// point replaces the raw one only where it keeps at least the raw point's clearance or r_s.
std::vector<Vec2> smoothPath(const std::vector<Vec2>& raw, int half, const VoronoiDiagram& d, double safe_radius) {
  if (half <= 0 || raw.size() < 3) return raw;
  const ObstacleGrid& g = d.grid();
  auto clearanceAt = [&](const Vec2& p) {
    int ix, iy;
    g.cellOf(p, ix, iy);
    return g.inside(ix, iy) ? d.clearance(g.index(ix, iy)) : -kInf;
  };
  std::vector<Vec2> out = raw;
  const int n = int(raw.size());
  for (int i = 1; i + 1 < n; ++i) {
    const int h = std::min({half, i, n - 1 - i});
    Vec2 sum;
    for (int k = i - h; k <= i + h; ++k) sum = sum + raw[std::size_t(k)];
    const Vec2 p = sum * (1.0 / (2 * h + 1));
    if (clearanceAt(p) >= std::min(safe_radius, clearanceAt(raw[std::size_t(i)]))) out[std::size_t(i)] = p;
  }
  return out;
}

}  // namespace

RoadmapPath searchRoadmap(const VoronoiDiagram& d, const PlanningProblem& problem, double smoothing) {
  RoadmapPath out;
  const ObstacleGrid& g = d.grid();
  CellSearch search(d, problem.vehicle.safe_radius);
  auto cellAt = [&](const Vec2& p) {
    int ix, iy;
    g.cellOf(p, ix, iy);
    return g.inside(ix, iy) && !g.occupied(g.index(ix, iy)) ? g.index(ix, iy) : kNone;
  };
  const std::size_t start = cellAt(problem.start.position()), goal = cellAt(problem.goal);
  if (start == kNone || goal == kNone) {
    out.message = std::string(start == kNone ? "the start" : "the goal") + " lies in an obstacle or outside the room";
    return out;
  }
  const std::vector<int> comp = skeletonComponents(d, search);

  const std::size_t entry = search.nearest(start, [&](std::size_t i) { return comp[i] != kNoComponent; });
  if (entry == kNone) {
    out.message = "no Voronoi edge with clearance >= r_s is reachable from the start";
    return out;
  }
  const std::vector<std::size_t> access_start = search.pathTo(entry);
  const int c = comp[entry];
  const std::size_t exit = search.nearest(goal, [&](std::size_t i) { return comp[i] == c; });
  if (exit == kNone) {
    out.message = "the goal cannot be reached from the start: no corridor of width 2 r_s leads to it";
    return out;
  }
  std::vector<std::size_t> access_goal = search.pathTo(exit);  // goal ... exit
  if (!search.shortest(entry, exit, [&](std::size_t i) { return comp[i] == c; })) {
    out.message = "internal: no path along a connected skeleton component";  // cannot happen
    return out;
  }
  const std::vector<std::size_t> along = search.pathTo(exit);  // entry ... exit

  std::vector<Vec2> raw;
  auto append = [&](std::size_t i) {
    const int nx = g.width();
    raw.push_back(g.cellCenter(int(i % std::size_t(nx)), int(i / std::size_t(nx))));
  };
  for (std::size_t i : access_start) append(i);
  for (std::size_t k = 1; k < along.size(); ++k) append(along[k]);
  for (std::size_t k = access_goal.size() - 1; k-- > 0;) append(access_goal[k]);
  if (raw.size() < 2) {
    raw = {problem.start.position(), problem.goal};
  } else {
    raw.front() = problem.start.position();
    raw.back() = problem.goal;
  }

  out.points = smoothPath(raw, int(std::lround(smoothing / (2 * g.resolution()))), d, problem.vehicle.safe_radius);
  out.access_start_cells = access_start.size();
  out.skeleton_cells = along.size();
  out.access_goal_cells = access_goal.size();
  out.found = true;
  return out;
}

RoadmapPath planVoronoiPath(const PlanningProblem& problem, const VoronoiOptions& options) {
  const ObstacleGrid grid(problem, options.resolution);
  const VoronoiDiagram diagram(grid);
  return searchRoadmap(diagram, problem, options.smoothing);
}

}  // namespace lightnav::planning
