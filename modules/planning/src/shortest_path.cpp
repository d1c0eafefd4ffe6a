#include "lightnav/planning/shortest_path.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "lightnav/planning/srp.h"

namespace lightnav::planning {

const char* toString(ShortestPathStatus s) {
  switch (s) {
    case ShortestPathStatus::Found: return "found";
    case ShortestPathStatus::NoPath: return "no_path";
    case ShortestPathStatus::StartBlocked: return "start_blocked";
    case ShortestPathStatus::GoalBlocked: return "goal_blocked";
  }
  return "no_path";
}

namespace {

// Touching a boundary is allowed: tangent segments meet their discs at exactly the radius (m).
constexpr double kTolerance = 1e-7;

double wrapTo2Pi(double a) {
  a = std::fmod(a, 2 * kPi);
  return a < 0 ? a + 2 * kPi : a;
}

struct Box {
  double min_x, max_x, min_y, max_y;
  bool contains(const Vec2& p) const {
    return p.x >= min_x - kTolerance && p.x <= max_x + kTolerance && p.y >= min_y - kTolerance && p.y <= max_y + kTolerance;
  }
};

bool insideSomeCircle(const Vec2& p, const std::vector<Circle>& circles) {
  for (const Circle& c : circles)
    if ((p - c.center).norm() < c.radius - kTolerance) return true;
  return false;
}

bool segmentFree(const Vec2& a, const Vec2& b, const std::vector<Circle>& circles, const Box& box) {
  if (!box.contains(a) || !box.contains(b)) return false;  // the box is convex
  for (const Circle& c : circles)
    if (pointSegmentDistance(c.center, a, b) < c.radius - kTolerance) return false;
  return true;
}

// An open range of boundary angles (rad) that a path along the disc cannot use.
struct BlockedRange {
  double center, half;  // half >= pi: the whole boundary
};

// The boundary points c + r (cos t, sin t) with cos(t - direction) > a, as a range (none if a >= 1).
void addRangeWhereCosineExceeds(double direction, double a, std::vector<BlockedRange>& out) {
  if (a >= 1) return;
  out.push_back({direction, a <= -1 ? 2 * kPi : std::acos(a)});
}

// Where disc i's boundary lies inside another disc or outside the box.
std::vector<BlockedRange> blockedRanges(std::size_t i, const std::vector<Circle>& circles, const Box& box) {
  const Circle& ci = circles[i];
  std::vector<BlockedRange> out;
  for (std::size_t j = 0; j < circles.size(); ++j) {
    if (j == i) continue;
    const Circle& cj = circles[j];
    const Vec2 d = cj.center - ci.center;
    const double dist = d.norm();
    if (dist < 1e-12) {
      if (cj.radius > ci.radius) out.push_back({0, 2 * kPi});  // concentric and larger: all inside
      continue;
    }
    // |c_i + r_i e(t) - c_j| < r_j  <=>  cos(t - angle(d)) > (r_i^2 + dist^2 - r_j^2) / (2 r_i dist)
    addRangeWhereCosineExceeds(std::atan2(d.y, d.x),
                               (ci.radius * ci.radius + dist * dist - cj.radius * cj.radius) / (2 * ci.radius * dist), out);
  }
  // Wall with outward normal u at offset L (inside: u.p <= L): blocked where cos(t - angle(u)) > (L - u.c) / r.
  const double r = ci.radius;
  addRangeWhereCosineExceeds(kPi, (ci.center.x - box.min_x) / r, out);
  addRangeWhereCosineExceeds(0, (box.max_x - ci.center.x) / r, out);
  addRangeWhereCosineExceeds(-kPi / 2, (ci.center.y - box.min_y) / r, out);
  addRangeWhereCosineExceeds(kPi / 2, (box.max_y - ci.center.y) / r, out);
  return out;
}

// True if the counter-clockwise arc from angle `from` through `sweep` (0..2 pi) meets no blocked range.
bool arcFree(const std::vector<BlockedRange>& blocked, double from, double sweep) {
  for (const BlockedRange& b : blocked) {
    if (b.half >= kPi) return false;
    const double start = wrapTo2Pi(b.center - b.half - from);  // the range's start, relative to the arc's
    const double end = start + 2 * b.half;
    if (start < sweep - 1e-9 || end > 2 * kPi + 1e-9) return false;
  }
  return true;
}

struct Edge {
  int to;
  double cost;
};

class TangentGraph {
 public:
  TangentGraph(const ShortestPathRequest& request, const Box& box) : circles_(request.circles), box_(box), on_circle_(circles_.size()) {
    addNode(request.start, -1, 0);
    addNode(request.goal, -1, 0);
  }

  // A segment between two points, each on disc `ca`/`cb` at angle `ta`/`tb` (-1: the start or goal
  // node `na`/`nb` itself), added if free.
  void addSegment(const Vec2& a, int ca, double ta, const Vec2& b, int cb, double tb, int na = -1, int nb = -1) {
    if (!segmentFree(a, b, circles_, box_)) return;
    const int ia = na >= 0 ? na : addNode(a, ca, ta);
    const int ib = nb >= 0 ? nb : addNode(b, cb, tb);
    link(ia, ib, (b - a).norm());
  }

  // Joins neighbouring tangent points on each disc by their arc, where it is free.
  void addArcs() {
    for (std::size_t c = 0; c < circles_.size(); ++c) {
      std::vector<int>& nodes = on_circle_[c];
      if (nodes.size() < 2) continue;
      std::sort(nodes.begin(), nodes.end(), [&](int a, int b) { return nodes_[a].angle < nodes_[b].angle; });
      const std::vector<BlockedRange> blocked = blockedRanges(c, circles_, box_);
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        const int a = nodes[k], b = nodes[(k + 1) % nodes.size()];
        const double sweep = wrapTo2Pi(nodes_[b].angle - nodes_[a].angle);
        if (arcFree(blocked, nodes_[a].angle, sweep)) link(a, b, circles_[c].radius * sweep);
      }
    }
  }

  ShortestPath solve() const {
    const std::size_t n = nodes_.size();
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<int> prev(n, -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    dist[0] = 0;
    open.push({0, 0});
    while (!open.empty()) {
      const auto [d, u] = open.top();
      open.pop();
      if (d > dist[u]) continue;
      if (u == 1) break;
      for (const Edge& e : edges_[u])
        if (d + e.cost < dist[e.to]) {
          dist[e.to] = d + e.cost;
          prev[e.to] = u;
          open.push({dist[e.to], e.to});
        }
    }
    ShortestPath out;
    if (!std::isfinite(dist[1])) return out;
    out.status = ShortestPathStatus::Found;
    out.length = dist[1];
    for (int v = 1; v >= 0; v = prev[v]) out.vertices.push_back(nodes_[v].p);
    std::reverse(out.vertices.begin(), out.vertices.end());
    return out;
  }

 private:
  struct Node {
    Vec2 p;
    double angle;  // on its disc (rad)
  };

  int addNode(const Vec2& p, int circle, double angle) {
    nodes_.push_back({p, wrapTo2Pi(angle)});
    edges_.emplace_back();
    const int id = int(nodes_.size()) - 1;
    if (circle >= 0) on_circle_[std::size_t(circle)].push_back(id);
    return id;
  }
  void link(int a, int b, double cost) {
    edges_[a].push_back({b, cost});
    edges_[b].push_back({a, cost});
  }

  const std::vector<Circle>& circles_;
  Box box_;
  std::vector<Node> nodes_;
  std::vector<std::vector<Edge>> edges_;
  std::vector<std::vector<int>> on_circle_;  // node ids per disc
};

Vec2 onCircle(const Circle& c, double angle) { return {c.center.x + c.radius * std::cos(angle), c.center.y + c.radius * std::sin(angle)}; }

// The two tangents from point node `node` at p to disc c.
void addPointTangents(TangentGraph& g, int node, const Vec2& p, int c, const Circle& circle) {
  const Vec2 d = p - circle.center;
  const double dist = d.norm();
  if (dist <= circle.radius) return;
  const double base = std::atan2(d.y, d.x), spread = std::acos(circle.radius / dist);
  for (const double t : {base + spread, base - spread}) g.addSegment(p, -1, 0, onCircle(circle, t), c, t, node);
}

// The outer and inner common tangents of discs a and b.
void addCircleTangents(TangentGraph& g, int ia, const Circle& a, int ib, const Circle& b) {
  const Vec2 d = b.center - a.center;
  const double dist = d.norm(), base = std::atan2(d.y, d.x);
  // Outer: both tangent points along the same normal n, (c_b - c_a).n = r_a - r_b.
  if (dist > std::abs(a.radius - b.radius) + 1e-12) {
    const double spread = std::acos((a.radius - b.radius) / dist);
    for (const double t : {base + spread, base - spread}) g.addSegment(onCircle(a, t), ia, t, onCircle(b, t), ib, t);
  }
  // Inner: opposite normals, (c_b - c_a).n = r_a + r_b.
  if (dist > a.radius + b.radius + 1e-12) {
    const double spread = std::acos((a.radius + b.radius) / dist);
    for (const double t : {base + spread, base - spread}) g.addSegment(onCircle(a, t), ia, t, onCircle(b, t + kPi), ib, t + kPi);
  }
}

}  // namespace

ShortestPath shortestPathAmongCircles(const ShortestPathRequest& request) {
  const Box box{request.room.min_x + request.wall_margin, request.room.max_x - request.wall_margin,
                request.room.min_y + request.wall_margin, request.room.max_y - request.wall_margin};
  ShortestPath out;
  if (!box.contains(request.start) || insideSomeCircle(request.start, request.circles)) {
    out.status = ShortestPathStatus::StartBlocked;
    return out;
  }
  if (!box.contains(request.goal) || insideSomeCircle(request.goal, request.circles)) {
    out.status = ShortestPathStatus::GoalBlocked;
    return out;
  }
  TangentGraph g(request, box);
  const std::vector<Circle>& circles = request.circles;
  g.addSegment(request.start, -1, 0, request.goal, -1, 0, 0, 1);
  for (std::size_t i = 0; i < circles.size(); ++i) {
    addPointTangents(g, 0, request.start, int(i), circles[i]);
    addPointTangents(g, 1, request.goal, int(i), circles[i]);
    for (std::size_t j = i + 1; j < circles.size(); ++j) addCircleTangents(g, int(i), circles[i], int(j), circles[j]);
  }
  g.addArcs();
  return g.solve();
}

ShortestPath shortestSrpPath(const PlanningProblem& problem) {
  ShortestPathRequest r;
  r.start = problem.start.position();
  r.goal = problem.goal;
  r.circles = srpCircles(problem.obstacles, problem.vehicle.safe_radius);
  r.room = problem.room;
  r.wall_margin = problem.vehicle.safe_radius;
  return shortestPathAmongCircles(r);
}

}  // namespace lightnav::planning
