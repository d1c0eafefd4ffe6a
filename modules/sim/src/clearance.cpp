#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "lightnav/sim/simulator.h"

namespace lightnav::sim {

double carClearance(const world::Scenario& s, const Pose2& pose, double t) {
  const OrientedRect car{pose.position(), s.car.length, s.car.width, pose.theta};
  double d = std::numeric_limits<double>::infinity();
  for (const auto& c : car.corners()) {
    d = std::min({d, c.x - s.room.minX(), s.room.maxX() - c.x, c.y - s.room.minY(), s.room.maxY() - c.y});
  }
  d = std::max(d, 0.0);
  for (const auto& o : s.obstacles) {
    if (o.shape == world::ObstacleShape::Cylinder)
      d = std::min(d, rectCircleDistance(car, Circle{o.centerAt(t), o.length / 2}));
    else
      d = std::min(d, rectRectDistance(car, o.footprintAt(t)));
  }
  return d;
}

}  // namespace lightnav::sim

namespace lightnav::sim {
namespace {

constexpr double kContactTolerance = 1e-3;  // m: "touching" for the conservative advancement
constexpr int kMaxAdvances = 200;

// `from` when touching then, else the first time in (from, limit) at which `distance(tau)` is within
// kContactTolerance, for a distance that shrinks at most at `closing_speed` (m/s): an advance by the
// distance left cannot pass the first contact (by at most the tolerance, the least advance).
// +infinity when none before `limit`.
template <typename Distance>
double advanceToContact(const Distance& distance, double closing_speed, double from, double limit) {
  const double inf = std::numeric_limits<double>::infinity();
  double tau = from;
  double d = distance(tau);
  if (d <= 0) return tau;
  for (int k = 0; k < kMaxAdvances; ++k) {
    tau += std::max(d, kContactTolerance) / closing_speed;
    if (tau >= limit) return inf;
    d = distance(tau);
    if (d <= kContactTolerance) return tau;
  }
  return inf;
}

using Quad = std::array<Vec2, 4>;

// The extent of `q` along `axis`.
void project(const Quad& q, const Vec2& axis, double& lo, double& hi) {
  lo = hi = q[0].dot(axis);
  for (int i = 1; i < 4; ++i) {
    const double p = q[i].dot(axis);
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  }
}

double pointSegmentDistance2(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.dot(ab);
  const double f = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  const Vec2 d = p - (a + ab * f);
  return d.dot(d);
}

// Distance between two rectangles given by their corners (0 when they overlap): the same as
// rectRectDistance, without its trigonometry, for a sweep that only translates one of them.
double quadDistance(const Quad& a, const Quad& b) {
  const Vec2 axes[4] = {a[1] - a[0], a[2] - a[1], b[1] - b[0], b[2] - b[1]};
  bool separated = false;
  for (const Vec2& axis : axes) {
    double alo, ahi, blo, bhi;
    project(a, axis, alo, ahi);
    project(b, axis, blo, bhi);
    if (ahi < blo || bhi < alo) {
      separated = true;
      break;
    }
  }
  if (!separated) return 0.0;
  double d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      d2 = std::min({d2, pointSegmentDistance2(a[i], b[j], b[(j + 1) % 4]), pointSegmentDistance2(b[i], a[j], a[(j + 1) % 4])});
  return std::sqrt(d2);
}

Quad shifted(const Quad& q, const Vec2& by) { return {q[0] + by, q[1] + by, q[2] + by, q[3] + by}; }

}  // namespace

double carTimeToCollision(const world::Scenario& s, const Pose2& pose, const Vec2& velocity, double t,
                          double horizon_s) {
  const double inf = std::numeric_limits<double>::infinity();
  const OrientedRect car{pose.position(), s.car.length, s.car.width, pose.theta};
  // Walls: each corner reaches a wall line at a time in closed form.
  double best = inf;
  for (const auto& c : car.corners()) {
    if (c.x <= s.room.minX() || c.x >= s.room.maxX() || c.y <= s.room.minY() || c.y >= s.room.maxY()) return 0;
    if (velocity.x > 0) best = std::min(best, (s.room.maxX() - c.x) / velocity.x);
    if (velocity.x < 0) best = std::min(best, (s.room.minX() - c.x) / velocity.x);
    if (velocity.y > 0) best = std::min(best, (s.room.maxY() - c.y) / velocity.y);
    if (velocity.y < 0) best = std::min(best, (s.room.minY() - c.y) / velocity.y);
  }
  if (best >= horizon_s) best = inf;
  // Obstacles: in the obstacle's frame the car translates with the relative velocity. Their
  // enclosing circles tell cheaply which ones the sweep can reach, and from when.
  const double dt = 0.01;
  const double carRadius = halfDiagonal(car.length, car.width);
  const Quad carCorners = car.corners();
  const double cosYaw = std::cos(car.yaw), sinYaw = std::sin(car.yaw);
  for (const auto& o : s.obstacles) {
    const Vec2 at = o.centerAt(t);
    const Vec2 rel = o.isMoving() ? velocity - (o.centerAt(t + dt) - at) * (1 / dt) : velocity;
    const double speed = std::sqrt(rel.dot(rel));
    const double limit = std::min(best, horizon_s);
    const double reach = carRadius + 0.5 * (o.shape == world::ObstacleShape::Cylinder
                                                ? o.length
                                                : std::sqrt(o.length * o.length + o.width * o.width));
    const Vec2 w = at - car.center;
    double from = 0;
    if (speed > 0) {
      const Vec2 u = rel * (1 / speed);
      const double along = w.dot(u), across = std::abs(w.cross(u));
      if (across > reach || (along <= 0 && w.dot(w) > reach * reach)) continue;  // passes wide, or is left behind
      // When the circles first meet: the rectangles cannot touch before.
      from = std::max(0.0, (along - std::sqrt(reach * reach - across * across)) / speed);
      if (from >= limit) continue;
    } else if (w.dot(w) > reach * reach) {
      continue;  // neither moves: it can only touch now
    }
    double hit;
    if (o.shape == world::ObstacleShape::Cylinder) {
      hit = advanceToContact([&](double tau) {  // the disc's centre in the car's frame
        const Vec2 d = at - (car.center + rel * tau);
        const double lx = std::abs(cosYaw * d.x + sinYaw * d.y) - car.length / 2;
        const double ly = std::abs(-sinYaw * d.x + cosYaw * d.y) - car.width / 2;
        return std::max(0.0, std::hypot(std::max(lx, 0.0), std::max(ly, 0.0)) - o.length / 2);
      }, speed, from, limit);
    } else {
      const Quad box = OrientedRect{at, o.length, o.width, o.yaw}.corners();
      hit = advanceToContact([&](double tau) { return quadDistance(shifted(carCorners, rel * tau), box); }, speed, from, limit);
    }
    best = std::min(best, hit);
  }
  return best;
}

}  // namespace lightnav::sim
