#pragma once
// A guide route around circular obstacles: A* on an 8-connected grid over the room (cells inside a
// grown circle or near a wall are blocked), then shortened by line of sight. The CLF-CBF controller
// steers toward a point ahead on this route (a sub-goal) instead of straight at the target, which
// resolves the deadlocks a purely local CLF-CBF-QP meets in front of obstacle clusters.
// A* with the octile-distance heuristic expands a band around the route, so in rooms of constant
// obstacle density its cost grows with the route's length, not with the room's area.
#include <optional>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/planning/problem.h"

namespace lightnav::planning {

struct GridRouteRequest {
  Vec2 start, goal;
  std::vector<Circle> circles;  // already grown by whatever clearance the route must keep
  RoomBounds room;
  double wall_margin = 0.25;    // blocked band along the walls (m)
  double resolution = 0.1;      // cell size (m)
  // Cells within max(1.5 cells, free_radius) of the start and the goal are free, so a start or goal
  // inside the grown part of a circle can still leave it (m).
  double free_radius = 0.0;
};

// The route as a polyline from start to goal, or nullopt if the goal cannot be reached on the grid.
std::optional<std::vector<Vec2>> gridRoute(const GridRouteRequest& request);

// Follows a route: the point `lookahead` metres of route ahead of where the car projects on it.
// Progress along the route never goes backwards.
class RouteCarrot {
 public:
  RouteCarrot() = default;
  explicit RouteCarrot(std::vector<Vec2> route);
  bool empty() const { return route_.size() < 2; }
  Vec2 carrot(const Vec2& car, double lookahead);
  const std::vector<Vec2>& route() const { return route_; }
  // Route length left from the car's projection found by the last carrot() call, plus the car's
  // distance to that projection (m).
  double remaining(const Vec2& car) const;

 private:
  std::vector<Vec2> route_;
  std::size_t segment_ = 0;
  Vec2 projection_;  // of the car on segment_, at the last carrot() call
};

}  // namespace lightnav::planning
