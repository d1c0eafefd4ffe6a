#pragma once
// SRP (the paper's "specific required parameter", section III.D): every obstacle is replaced by the
// circle that encloses it, radius r_Oi = sqrt((l/2)^2 + (w/2)^2), and the car of safe radius r_s must
// keep its midpoint at least r_i = r_s + r_Oi from the circle's centre:
//   h_i(x, y) = (x - x_i)^2 + (y - y_i)^2 - r_i^2 >= 0.
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/planning/problem.h"

namespace lightnav::planning {

// The enclosing circle of one obstacle (a disc encloses itself).
Circle enclosingCircle(const MapObstacle& obstacle);

// The SRP safety circles of all obstacles: enclosing circle grown by the safe radius r_s.
std::vector<Circle> srpCircles(const std::vector<MapObstacle>& obstacles, double safe_radius);

// h_i of the paper for one safety circle at point p.
inline double srpBarrier(const Circle& c, const Vec2& p) {
  const Vec2 d = p - c.center;
  return d.dot(d) - c.radius * c.radius;
}

// min_i h_i at p (+inf when there are no circles).
double minSrpBarrier(const std::vector<Circle>& circles, const Vec2& p);

// Whether the car's centre may stand at q: inside the room's walls by the safe radius plus `margin`
// and at least `margin` outside every circle of `srp` (problem.obstacles' SRP circles) (m).
bool standsClear(const Vec2& q, const PlanningProblem& problem, const std::vector<Circle>& srp, double margin = 0);

// A uniform-grid index over circles so a controller looks only at those near the car: the cost of
// a query does not grow with the number of obstacles in the room.
class CircleIndex {
 public:
  CircleIndex() = default;
  CircleIndex(std::vector<Circle> circles, double cell_size);
  // Indices of circles whose boundary is within `range` of p.
  void near(const Vec2& p, double range, std::vector<int>& out) const;
  // True if p lies strictly inside some circle (a point query, no allocation).
  bool covers(const Vec2& p) const;
  const std::vector<Circle>& circles() const { return circles_; }

 private:
  std::vector<Circle> circles_;
  double cell_ = 1.0, ox_ = 0, oy_ = 0, max_radius_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;
};

}  // namespace lightnav::planning
