#include "lightnav/planning/apf/apf_potential.h"

#include <algorithm>
#include <cmath>

namespace lightnav::planning {

FootprintDistance footprintDistance(const MapObstacle& obstacle, const Vec2& p) {
  const OrientedRect& r = obstacle.rect;
  FootprintDistance out;
  if (obstacle.round) {
    const Vec2 d = p - r.center;
    const double n = d.norm();
    out.distance = std::max(0.0, n - r.length / 2);
    out.gradient = n > 1e-12 ? d * (1.0 / n) : Vec2{1, 0};
    return out;
  }
  // In the rectangle's frame the nearest point is the clamped point.
  const double c = std::cos(r.yaw), s = std::sin(r.yaw);
  const Vec2 d = p - r.center;
  const double lx = c * d.x + s * d.y, ly = -s * d.x + c * d.y;
  const double hx = r.length / 2, hy = r.width / 2;
  const double ex = std::abs(lx) - hx, ey = std::abs(ly) - hy;  // > 0: outside that pair of faces
  double gx = 0, gy = 0;
  if (ex > 0 || ey > 0) {
    const double ox = std::max(ex, 0.0) * (lx < 0 ? -1 : 1), oy = std::max(ey, 0.0) * (ly < 0 ? -1 : 1);
    out.distance = std::hypot(ox, oy);
    gx = ox / out.distance;
    gy = oy / out.distance;
  } else {
    // Inside: the distance to the boundary is smallest through the face of least penetration.
    out.distance = 0;
    if (ex > ey) gx = lx < 0 ? -1 : 1;
    else gy = ly < 0 ? -1 : 1;
  }
  out.gradient = {c * gx - s * gy, s * gx + c * gy};
  return out;
}

namespace {
std::vector<Circle> enclosingCircles(const std::vector<MapObstacle>& obstacles) {
  std::vector<Circle> out;
  out.reserve(obstacles.size());
  for (const auto& o : obstacles) out.push_back(enclosingCircle(o));
  return out;
}
}  // namespace

ApfPotential::ApfPotential(const ApfOptions& options, const PlanningProblem& problem)
    : o_(options), problem_(problem),
      index_(enclosingCircles(problem.obstacles), std::max(1.0, problem.vehicle.safe_radius + options.influence)) {}

void ApfPotential::addRepulsion(double clearance, const Vec2& grad_clearance, PotentialSample& s) const {
  const double rho = clearance - problem_.vehicle.safe_radius;
  if (rho > o_.influence) return;
  const double r = std::max(rho, o_.min_distance);
  const double a = 1.0 / r - 1.0 / o_.influence;
  s.u_rep += 0.5 * o_.k_rep * a * a;
  s.grad_rep = s.grad_rep - grad_clearance * (o_.k_rep * a / (r * r));
}

PotentialSample ApfPotential::evaluate(const Vec2& p) const {
  PotentialSample s;
  const Vec2 e = p - problem_.goal;
  const double d = e.norm();
  const double k = o_.k_att, ds = o_.switch_distance;
  if (d <= ds) {
    s.u_att = 0.5 * k * d * d;
    s.grad_att = e * k;
  } else {
    s.u_att = k * ds * d - 0.5 * k * ds * ds;
    s.grad_att = e * (k * ds / d);
  }
  index_.near(p, problem_.vehicle.safe_radius + o_.influence, near_);
  for (int i : near_) {
    const FootprintDistance f = footprintDistance(problem_.obstacles[std::size_t(i)], p);
    addRepulsion(f.distance, f.gradient, s);
  }
  if (o_.walls) {
    const RoomBounds& b = problem_.room;
    addRepulsion(p.x - b.min_x, {1, 0}, s);
    addRepulsion(b.max_x - p.x, {-1, 0}, s);
    addRepulsion(p.y - b.min_y, {0, 1}, s);
    addRepulsion(b.max_y - p.y, {0, -1}, s);
  }
  return s;
}

}  // namespace lightnav::planning
