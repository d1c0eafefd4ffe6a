#pragma once
// What the local planner is given each control cycle and what it returns. Plain values only, so the
// navigation loop and tests build without Ipopt headers.
#include <string>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/planning/problem.h"

namespace lightnav::local {

// An obstacle as the local planner sees it: a disc, possibly moving at a constant predicted velocity.
// Rectangles are handed over as their circle covers, depth points as small discs.
struct LocalObstacle {
  Vec2 center;        // position at the problem's time 0 (m, map frame)
  double radius = 0;  // the obstacle's own radius (m); the band keeps `clearance` beyond it
  Vec2 velocity;      // predicted velocity (m/s); zero for a static obstacle
  // How fast the radius grows with the prediction's time (m/s): an obstacle predicted from an old
  // sighting may have turned or sped up since. Zero for what is seen now.
  double growth = 0;

  Vec2 centerAt(double t) const { return center + velocity * t; }  // at the band's time t (s)
  double radiusAt(double t) const { return radius + growth * t; }
  bool changesWithTime() const { return velocity.x != 0 || velocity.y != 0 || growth != 0; }
};

// A straight wall as the local planner sees it: a half-plane, free where normal . p >= offset. One
// linear constraint per band pose near it, where a row of discs along the face would need a dozen.
struct LocalWall {
  Vec2 normal;        // unit normal, pointing into the free side
  double offset = 0;  // normal . p on the wall's face (m)
  double distance(const Vec2& p) const { return normal.dot(p) - offset; }  // signed, > 0 on the free side (m)
};

struct LocalProblem {
  Pose2 start;                      // the car's pose now (map frame)
  double v = 0, omega = 0;          // its speeds now (m/s, rad/s), the band's initial velocity
  // The global reference ahead of the car, from about the car's position on (poses in the map frame,
  // spacing free). The band ends at the look-ahead point on it.
  std::vector<Pose2> reference;
  // The reference's last pose is the goal: the band may end there and come to rest.
  bool reference_ends_at_goal = false;
  std::vector<LocalObstacle> obstacles;
  std::vector<LocalWall> walls;     // the band keeps `clearance` from each wall's face too
  planning::VehicleLimits vehicle;  // v_max, omega_max (the band's velocity bounds)
  // Required distance from the car's centre to every obstacle's boundary and wall face (m): the car's radius plus
  // a margin, grown by the caller with the pose uncertainty.
  double clearance = 0.25;
};

enum class LocalStatus {
  Ok,          // an optimised band that satisfies every constraint
  Infeasible,  // the solver found no feasible band: the command is a stop
  Failed,      // solver error (invalid input, e.g. an empty reference, throws instead): the command is a stop
};
const char* toString(LocalStatus s);  // "ok" | "infeasible" | "failed"

struct LocalPlan {
  LocalStatus status = LocalStatus::Failed;
  std::string message;               // a human sentence for logs
  std::vector<Pose2> poses;          // the band, poses[0] = start
  std::vector<double> dt;            // time intervals between consecutive poses (s), size poses - 1
  double v = 0, omega = 0;           // the command to apply now (m/s, rad/s)
  int iterations = 0;                // solver iterations
  double solve_ms = 0;               // wall-clock time (not deterministic)
  bool ok() const { return status == LocalStatus::Ok; }
};

}  // namespace lightnav::local
