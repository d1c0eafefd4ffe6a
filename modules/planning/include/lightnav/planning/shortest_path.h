#pragma once
// The exact shortest path of a point among discs inside an axis-aligned box: the yardstick the
// studies measure the planners' paths against (the SRP circles grown by the safe radius, the walls
// less the safe radius). It shares no code with any planner's route search.
//
// Method (the tangent graph): a shortest path among discs is made of straight segments tangent to
// the discs (or ending at the start or goal) and arcs along the discs' boundaries. The graph's
// nodes are the start, the goal and the tangent points of every free segment (start or goal to a
// disc, disc to disc: the two outer and the two inner tangents); its edges are those segments and
// the free arcs between neighbouring tangent points on each disc. Dijkstra on it gives the length.
// The box is convex, so it only blocks: a segment is inside it when its ends are, and an arc must
// not leave it. Discs may overlap; the parts of a boundary inside another disc are blocked.
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/planning/problem.h"

namespace lightnav::planning {

struct ShortestPathRequest {
  Vec2 start, goal;
  std::vector<Circle> circles;  // the regions to stay out of (their boundaries may be touched)
  RoomBounds room;
  double wall_margin = 0.0;     // the box is the room less this on every side (m)
};

enum class ShortestPathStatus { Found, NoPath, StartBlocked, GoalBlocked };
// "found" | "no_path" | "start_blocked" | "goal_blocked"
const char* toString(ShortestPathStatus s);

struct ShortestPath {
  ShortestPathStatus status = ShortestPathStatus::NoPath;
  double length = 0;          // (m), when found
  // The start, the tangent points where the path meets or leaves a disc, the goal (consecutive
  // points on the same disc are joined by an arc, not a straight line).
  std::vector<Vec2> vertices;
  bool found() const { return status == ShortestPathStatus::Found; }
};

ShortestPath shortestPathAmongCircles(const ShortestPathRequest& request);

// The problem's shortest path from its start to its goal around its SRP circles (srp.h: each
// obstacle's enclosing circle grown by the safe radius), inside the walls less the safe radius: the
// geometry the CLF-CBF planner's barriers enforce on the car's midpoint.
ShortestPath shortestSrpPath(const PlanningProblem& problem);

}  // namespace lightnav::planning
