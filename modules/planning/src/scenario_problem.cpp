#include "lightnav/planning/scenario_problem.h"

namespace lightnav::planning {

std::vector<MapObstacle> priorMapObstacles(const world::Scenario& s) {
  std::vector<MapObstacle> out;
  for (const auto& o : s.obstacles) {
    if (!o.mapped || o.isMoving()) continue;
    out.push_back({o.footprintAt(0), o.shape == world::ObstacleShape::Cylinder});
  }
  return out;
}

PlanningProblem problemFromScenario(const world::Scenario& s, const world::Target& target) {
  PlanningProblem p;
  p.start = s.car.start;
  p.goal = target.position;
  p.goal_yaw = target.yaw;
  p.goal_tolerance = s.run.goal_tolerance;
  p.goal_yaw_tolerance = s.run.goal_yaw_tolerance;
  p.room = {s.room.minX(), s.room.maxX(), s.room.minY(), s.room.maxY()};
  p.obstacles = priorMapObstacles(s);
  p.vehicle.safe_radius = s.car.safe_radius;
  p.vehicle.v_max = s.car.v_max;
  p.vehicle.omega_max = s.car.omega_max;
  p.max_time = s.run.max_time;
  p.deadlock_time = s.run.deadlock_time;
  return p;
}

}  // namespace lightnav::planning
