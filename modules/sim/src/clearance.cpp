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
