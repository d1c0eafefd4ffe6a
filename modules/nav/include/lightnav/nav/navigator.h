#pragma once
// The navigation loop: each control cycle reads the robot's state, checks for the goal and for a
// stall, asks the controller for a command and sends it. Without a valid pose it stops the car and
// waits; with a search set (a map to relocalise in) it then turns in place to find a known view, and
// once the pose is valid again the controller goes on from it. Knows nothing of simulators or truth.
#include <vector>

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
  // With search_turn_rate > 0 (a map to relocalise in), a car lost search_after seconds instead
  // turns in place at that rate, while the turn sweeps no known obstacle (the disc of the safe
  // radius at its last valid pose is free), for at most search_time; still lost then: Lost.
  double search_after = 1.0;     // (s)
  double search_turn_rate = 0;   // (rad/s), 0: no search
  double search_time = 0;        // (s)
};

// The bounded in-place search for a known view, at start-up and after a loss: half the turn-rate
// limit, one full turn and one second more at most.
struct TurnSearch {
  double turn_rate = 0;  // (rad/s)
  double max_time = 0;   // (s)
};
TurnSearch turnSearch(double omega_max);

// True when a car at `pose` can turn in place without its footprint (within the safe radius)
// touching any of the problem's obstacles or walls.
bool turnInPlaceIsClear(const planning::PlanningProblem& problem, const Pose2& pose);

// What one cycle saw and did.
struct CycleRecord {
  RobotState state;
  double v = 0, omega = 0;  // command sent
  bool fallback = false;    // the controller used its safe fallback
  bool searching = false;   // lost, turning in place to find a known view
  std::vector<Pose2> local_path;  // the controller's local plan this cycle (empty: none, or not asked)
};

class Navigator {
 public:
  Navigator(RobotInterface& robot, planning::Controller& controller, const planning::PlanningProblem& problem,
            const NavigatorOptions& options);
  // One control cycle; returns Running until the run is over (the robot is then stopped).
  NavStatus cycle();
  const CycleRecord& last() const { return last_; }
  // The car reached the goal's position (latched) and is turning to its heading.
  bool atGoalPosition() const { return goal_latch_.held(); }

 private:
  RobotInterface& robot_;
  planning::Controller& controller_;
  planning::PlanningProblem problem_;
  NavigatorOptions options_;
  planning::ProgressMonitor progress_;
  planning::GoalLatch goal_latch_;  // at the goal's position: the final turn, whatever the estimate's wobble
  CycleRecord last_;
  NavStatus whileLost(const RobotState& s);

  double lost_since_ = -1;  // time the pose became invalid, < 0 while valid
  Pose2 last_valid_pose_;   // where the turn-in-place search checks its sweep
  double progress_from_ = 0;  // the stall check starts at this time (s)
  double last_cmd_v_ = 0, last_cmd_omega_ = 0;  // u_l of the controllers
};

}  // namespace lightnav::nav
