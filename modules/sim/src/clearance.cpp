#include <algorithm>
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

// 0 when touching now, else the first time in (0, limit) at which `distance(tau)` is within
// kContactTolerance, for a distance that shrinks at most at `closing_speed` (m/s): an advance by the
// distance left cannot pass the first contact (by at most the tolerance, the least advance).
// +infinity when none before `limit`.
template <typename Distance>
double advanceToContact(const Distance& distance, double closing_speed, double limit) {
  const double inf = std::numeric_limits<double>::infinity();
  double d = distance(0.0);
  if (d <= 0) return 0;
  if (closing_speed <= 0 || d >= closing_speed * limit) return inf;
  double tau = 0;
  for (int k = 0; k < kMaxAdvances; ++k) {
    tau += std::max(d, kContactTolerance) / closing_speed;
    if (tau >= limit) return inf;
    d = distance(tau);
    if (d <= kContactTolerance) return tau;
  }
  return inf;
}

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
  // Obstacles: in the obstacle's frame the car translates with the relative velocity.
  const double dt = 0.01;
  for (const auto& o : s.obstacles) {
    const Vec2 at = o.centerAt(t);
    const Vec2 rel = o.isMoving() ? velocity - (o.centerAt(t + dt) - at) * (1 / dt) : velocity;
    const double limit = std::min(best, horizon_s);
    double hit;
    if (o.shape == world::ObstacleShape::Cylinder) {
      const Circle disc{at, o.length / 2};
      hit = advanceToContact([&](double tau) {
        return rectCircleDistance(OrientedRect{car.center + rel * tau, car.length, car.width, car.yaw}, disc);
      }, rel.norm(), limit);
    } else {
      const OrientedRect box{at, o.length, o.width, o.yaw};
      hit = advanceToContact([&](double tau) {
        return rectRectDistance(OrientedRect{car.center + rel * tau, car.length, car.width, car.yaw}, box);
      }, rel.norm(), limit);
    }
    best = std::min(best, hit);
  }
  return best;
}

}  // namespace lightnav::sim
