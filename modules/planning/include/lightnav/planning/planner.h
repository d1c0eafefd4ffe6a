#pragma once
// The global-planner interface. A planner turns a PlanningProblem into a reference trajectory and,
// for runs without a local planner, provides the feedback controller that drives the car directly
// (for cbf: the CLF-CBF-QP evaluated online at the current state).
// Adding a planner: one new source file implementing GlobalPlanner and one line in planner_registry.cpp.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lightnav/planning/problem.h"

namespace lightnav::planning {

struct ControlInput {
  double t = 0;                 // (s)
  Pose2 pose;                   // the state the controller acts on
  double last_v = 0, last_omega = 0;  // the previous command (m/s, rad/s)
  bool at_goal_position = false;  // the caller's GoalLatch holds: turn to the goal heading wherever pose is
};

struct ControlOutput {
  double v = 0, omega = 0;      // command (m/s, rad/s)
  bool fallback = false;        // the nominal law was infeasible; a safe fallback was applied
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual ControlOutput compute(const ControlInput& in) = 0;
  // How far the car still has to go from `pose` as this controller sees it (m), e.g. along its path;
  // the deadlock check measures progress with it. nullopt: use the straight-line distance to the goal.
  virtual std::optional<double> distanceToGo(const Pose2& /*pose*/) const { return std::nullopt; }
  // The local plan the last compute() made (a band of poses from the car on), for reports; empty
  // when this controller makes none or made none that cycle.
  virtual std::vector<Pose2> localPath() const { return {}; }
};

// The command of any controller once the car is within the goal's position tolerance (or the
// caller's latch says so, in.at_goal_position): stop, and turn in place toward the target heading if
// it has one (omega = turn_gain * heading error, saturated). nullopt while the car is not there yet.
std::optional<ControlOutput> atGoalControl(const PlanningProblem& problem, const ControlInput& in, double turn_gain);

// controller.distanceToGo(pose), or the straight-line distance to the problem's goal.
double distanceToGo(const Controller& controller, const PlanningProblem& problem, const Pose2& pose);

class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  virtual std::string name() const = 0;
  // Plans from problem.start to problem.goal. Never throws for an unreachable goal: the status says.
  virtual PlanResult plan(const PlanningProblem& problem) = 0;
  // A controller that drives toward the goal from any state, given the plan made for this problem.
  virtual std::unique_ptr<Controller> makeController(const PlanningProblem& problem,
                                                     const PlanResult& plan) = 0;
};

}  // namespace lightnav::planning
