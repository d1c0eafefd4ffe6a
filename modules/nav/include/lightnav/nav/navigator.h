#pragma once
// The navigation loop: each control cycle reads the robot's state, checks for the goal and for a
// stall, asks the controller for a command and sends it; without a valid pose it stops the car and
// waits. Knows nothing of simulators or truth.
#include "lightnav/nav/robot_interface.h"
#include "lightnav/planning/planner.h"
#include "lightnav/planning/progress_monitor.h"

namespace lightnav::nav {

enum class NavStatus { Running, GoalReached, Deadlock, Timeout, Lost };

struct NavigatorOptions {
  double control_period = 0.05;  // (s)
  double max_time = 120;         // (s)
  // While the robot's pose is invalid (localisation lost) the car stands still; lost longer than
  // this ends the run (Lost).
  double max_lost_time = 3.0;    // (s)
};

// What one cycle saw and did.
struct CycleRecord {
  RobotState state;
  double v = 0, omega = 0;  // command sent
  bool fallback = false;    // the controller used its safe fallback
};

class Navigator {
 public:
  Navigator(RobotInterface& robot, planning::Controller& controller, const planning::PlanningProblem& problem,
            const NavigatorOptions& options);
  // One control cycle; returns Running until the run is over (the robot is then stopped).
  NavStatus cycle();
  const CycleRecord& last() const { return last_; }

 private:
  RobotInterface& robot_;
  planning::Controller& controller_;
  planning::PlanningProblem problem_;
  NavigatorOptions options_;
  planning::ProgressMonitor progress_;
  CycleRecord last_;
  double lost_since_ = -1;  // time the pose became invalid, < 0 while valid
  double last_cmd_v_ = 0, last_cmd_omega_ = 0;  // u_l of the controllers
};

}  // namespace lightnav::nav
