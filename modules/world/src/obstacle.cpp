#include <cmath>

#include "lightnav/world/scenario.h"

namespace lightnav::world {

const char* toString(ObstacleShape s) {
  switch (s) {
    case ObstacleShape::Table: return "table";
    case ObstacleShape::Box: return "box";
    case ObstacleShape::Cylinder: return "cylinder";
  }
  return "box";
}

Vec2 Obstacle::centerAt(double t) const {
  if (!isMoving()) return center;
  // Total length of one way along the waypoints; the obstacle goes there and back.
  double oneWay = 0;
  for (std::size_t i = 1; i < path.size(); ++i) oneWay += (path[i] - path[i - 1]).norm();
  if (oneWay <= 0) return path.front();
  double s = std::fmod(speed * t, 2 * oneWay);
  if (s > oneWay) s = 2 * oneWay - s;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double seg = (path[i] - path[i - 1]).norm();
    if (s <= seg || i + 1 == path.size()) {
      const double f = seg > 0 ? std::min(s / seg, 1.0) : 0.0;
      return path[i - 1] + (path[i] - path[i - 1]) * f;
    }
    s -= seg;
  }
  return path.back();
}

OrientedRect Obstacle::footprintAt(double t) const { return {centerAt(t), length, width, yaw}; }

double Obstacle::distanceAt(const Vec2& p, double t) const {
  if (shape == ObstacleShape::Cylinder) return std::max(0.0, (p - centerAt(t)).norm() - length / 2);
  return pointRectDistance(p, footprintAt(t));
}

const Target* Scenario::findTarget(const std::string& n) const {
  for (const auto& t : targets)
    if (t.name == n) return &t;
  return nullptr;
}

}  // namespace lightnav::world
