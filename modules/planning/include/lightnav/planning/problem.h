#pragma once
// What a global planner is given and what it returns (OMPL/Nav2 style: problem in, path and status
// out). Obstacles are the planner's view of the world: for `localization = truth` the scenario's
// mapped static obstacles, for `vslam` what the mapping stage extracted; never the simulator's truth.
#include <optional>
#include <string>
#include <vector>

#include "lightnav/common/geometry.h"

namespace lightnav::planning {

// An obstacle footprint as the planner knows it.
struct MapObstacle {
  OrientedRect rect;   // for a round obstacle, length = width = diameter
  bool round = false;  // a disc (cylinder) rather than a rectangle
};

// The unicycle the planners plan for (the paper's eq. 1).
struct VehicleLimits {
  double safe_radius = 0.25;  // r_s (m)
  double v_min = 0.0;         // (m/s); 0: no reversing
  double v_max = 0.5;         // (m/s)
  double omega_max = 1.0;     // (rad/s)
};

// Axis-aligned room walls (inner faces).
struct RoomBounds {
  double min_x = -5, max_x = 5, min_y = -5, max_y = 5;
};

struct PlanningProblem {
  Pose2 start;
  Vec2 goal;
  std::optional<double> goal_yaw;    // (rad) final heading, if the target fixes one
  double goal_tolerance = 0.10;      // (m)
  double goal_yaw_tolerance = 0.17;  // (rad)
  // (m) once within goal_tolerance, the position counts as reached while the car turns to goal_yaw
  // until it is this much farther off (GoalLatch)
  double goal_latch_margin = 0.10;
  RoomBounds room;
  std::vector<MapObstacle> obstacles;
  VehicleLimits vehicle;
  double max_time = 120;             // simulated time budget of a rollout (s)
  double deadlock_time = 5.0;        // no progress for this long is a deadlock (s)
};

// One state of a planned or driven trajectory.
struct TrajectorySample {
  double t = 0;                   // (s)
  Pose2 pose;
  double v = 0, omega = 0;        // command applied from this state (m/s, rad/s)
};

// NoPath: the planner proved before driving that no route reaches the goal (for cbf: none on the
// geometry its barriers enforce); Deadlock: it stalled on the way.
enum class PlanStatus { Reached, Deadlock, Timeout, Infeasible, Failed, NoPath };
// "goal" | "deadlock" | "timeout" | "infeasible" | "failed" | "no_path"
const char* toString(PlanStatus s);

struct PlanResult {
  PlanStatus status = PlanStatus::Failed;
  std::string message;                    // a human sentence for logs
  std::vector<TrajectorySample> trajectory;  // the global reference, start to end
  double plan_time_ms = 0;                // wall-clock time of plan() (not deterministic)
  int infeasible_steps = 0;               // controller steps that needed the safe fallback
  bool reached() const { return status == PlanStatus::Reached; }
  double pathLength() const;
};

// True when `pose` is within the problem's position (and, if set, heading) tolerance of the goal.
bool goalReached(const PlanningProblem& problem, const Pose2& pose);
bool goalPositionReached(const PlanningProblem& problem, const Pose2& pose);

// The goal's position as reached, latched (Nav2's latch_xy_goal_tolerance): once the car is within
// goal_tolerance it counts as there while it turns to the goal heading, unless it ends up
// goal_latch_margin farther off. Without the latch, a pose estimate that wobbles across the
// tolerance as the car turns flips the controller between the final turn and heading back to the
// goal, and the car dithers on the spot.
class GoalLatch {
 public:
  // Updates the latch with the car's pose; returns held().
  bool update(const PlanningProblem& problem, const Pose2& pose);
  bool held() const { return held_; }
  // held() and the heading (if the problem fixes one) within its tolerance.
  bool goalReached(const PlanningProblem& problem, const Pose2& pose) const;

 private:
  bool held_ = false;
};

}  // namespace lightnav::planning
