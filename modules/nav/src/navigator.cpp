#include "lightnav/nav/navigator.h"

namespace lightnav::nav {

Navigator::Navigator(RobotInterface& robot, planning::Controller& controller,
                     const planning::PlanningProblem& problem, const NavigatorOptions& options)
    : robot_(robot), controller_(controller), problem_(problem), options_(options),
      progress_(problem.deadlock_time, 0.02) {}

NavStatus Navigator::cycle() {
  const RobotState s = robot_.state();
  last_ = CycleRecord{s, 0.0, 0.0, false};
  if (s.pose_valid && planning::goalReached(problem_, s.pose)) {
    robot_.stop();
    return NavStatus::GoalReached;
  }
  if (s.t >= options_.max_time) {
    robot_.stop();
    return NavStatus::Timeout;
  }
  if (!s.pose_valid) {
    if (lost_since_ < 0) lost_since_ = s.t;
    robot_.stop();
    if (s.t - lost_since_ > options_.max_lost_time) return NavStatus::Lost;
    last_cmd_v_ = last_cmd_omega_ = 0;
    robot_.waitForNextCycle(options_.control_period);
    return NavStatus::Running;
  }
  lost_since_ = -1;
  if (!planning::goalPositionReached(problem_, s.pose) &&
      progress_.update(s.t, planning::distanceToGo(controller_, problem_, s.pose))) {
    robot_.stop();
    return NavStatus::Deadlock;
  }
  const planning::ControlOutput u = controller_.compute({s.t, s.pose, last_cmd_v_, last_cmd_omega_});
  last_.v = u.v;
  last_.omega = u.omega;
  last_.fallback = u.fallback;
  last_cmd_v_ = u.v;
  last_cmd_omega_ = u.omega;
  robot_.sendVelocityCommand(u.v, u.omega);
  robot_.waitForNextCycle(options_.control_period);
  return NavStatus::Running;
}

}  // namespace lightnav::nav
