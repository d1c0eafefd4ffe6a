#include "tangent_graph.h"

#include <cmath>
#include <limits>
#include <queue>

namespace lightnav::testutil {
namespace {

struct Node {
  Vec2 p;
  int circle;  // -1 for start/goal
};

Vec2 unit(double a) { return {std::cos(a), std::sin(a)}; }

bool segmentFree(const Vec2& p, const Vec2& q, const std::vector<Circle>& circles) {
  for (const auto& c : circles)
    if (pointSegmentDistance(c.center, p, q) < c.radius - 1e-7) return false;
  return true;
}

}  // namespace

double shortestPathAroundCircles(const Vec2& a, const Vec2& b, const std::vector<Circle>& circles) {
  std::vector<Node> nodes{{a, -1}, {b, -1}};
  std::vector<std::pair<int, int>> segments;  // node pairs joined by a tangent segment
  auto add = [&](const Vec2& p, int circle) {
    nodes.push_back({p, circle});
    return int(nodes.size()) - 1;
  };
  segments.push_back({0, 1});
  // Point-to-circle tangents.
  for (int e = 0; e < 2; ++e) {
    for (int i = 0; i < int(circles.size()); ++i) {
      const Circle& c = circles[i];
      const Vec2 d = nodes[e].p - c.center;
      const double dist = d.norm();
      if (dist <= c.radius) continue;
      const double phi = std::atan2(d.y, d.x), alpha = std::acos(c.radius / dist);
      for (double s : {-1.0, 1.0}) segments.push_back({e, add(c.center + unit(phi + s * alpha) * c.radius, i)});
    }
  }
  // Circle-to-circle tangents: two outer, two inner.
  for (int i = 0; i < int(circles.size()); ++i) {
    for (int j = i + 1; j < int(circles.size()); ++j) {
      const Circle &c1 = circles[i], &c2 = circles[j];
      const Vec2 d = c2.center - c1.center;
      const double dist = d.norm(), phi = std::atan2(d.y, d.x);
      if (dist <= std::abs(c1.radius - c2.radius)) continue;
      const double outer = std::acos((c1.radius - c2.radius) / dist);
      for (double s : {-1.0, 1.0}) {
        const Vec2 n = unit(phi + s * outer);
        segments.push_back({add(c1.center + n * c1.radius, i), add(c2.center + n * c2.radius, j)});
      }
      if (dist > c1.radius + c2.radius) {
        const double inner = std::acos((c1.radius + c2.radius) / dist);
        for (double s : {-1.0, 1.0}) {
          const Vec2 n = unit(phi + s * inner);
          segments.push_back({add(c1.center + n * c1.radius, i), add(c2.center - n * c2.radius, j)});
        }
      }
    }
  }
  std::vector<std::vector<std::pair<int, double>>> adj(nodes.size());
  for (const auto& [u, v] : segments) {
    if (!segmentFree(nodes[u].p, nodes[v].p, circles)) continue;
    const double L = (nodes[u].p - nodes[v].p).norm();
    adj[u].push_back({v, L});
    adj[v].push_back({u, L});
  }
  // Arcs between tangent points on the same circle (the shorter way round; circles are disjoint).
  for (int u = 2; u < int(nodes.size()); ++u) {
    for (int v = u + 1; v < int(nodes.size()); ++v) {
      if (nodes[u].circle != nodes[v].circle) continue;
      const Circle& c = circles[nodes[u].circle];
      const Vec2 du = nodes[u].p - c.center, dv = nodes[v].p - c.center;
      const double ang = std::abs(std::atan2(du.cross(dv), du.dot(dv)));
      adj[u].push_back({v, c.radius * ang});
      adj[v].push_back({u, c.radius * ang});
    }
  }
  std::vector<double> dist(nodes.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  dist[0] = 0;
  pq.push({0, 0});
  while (!pq.empty()) {
    const auto [d, u] = pq.top();
    pq.pop();
    if (d > dist[u]) continue;
    for (const auto& [v, w] : adj[u])
      if (d + w < dist[v]) {
        dist[v] = d + w;
        pq.push({dist[v], v});
      }
  }
  return dist[1];
}

}  // namespace lightnav::testutil
