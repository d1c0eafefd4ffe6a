#include "lightnav/planning/problem.h"

#include "lightnav/planning/planner.h"

#include <algorithm>
#include <cmath>

namespace lightnav::planning {

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Reached: return "goal";
    case PlanStatus::Deadlock: return "deadlock";
    case PlanStatus::Timeout: return "timeout";
    case PlanStatus::Infeasible: return "infeasible";
    case PlanStatus::Failed: return "failed";
    case PlanStatus::NoPath: return "no_path";
  }
  return "failed";
}

double PlanResult::pathLength() const {
  double L = 0;
  for (std::size_t i = 1; i < trajectory.size(); ++i)
    L += (trajectory[i].pose.position() - trajectory[i - 1].pose.position()).norm();
  return L;
}

double distanceToGo(const Controller& controller, const PlanningProblem& p, const Pose2& pose) {
  return controller.distanceToGo(pose).value_or((pose.position() - p.goal).norm());
}

std::optional<ControlOutput> atGoalControl(const PlanningProblem& p, const ControlInput& in, double turn_gain) {
  if (!in.at_goal_position && !goalPositionReached(p, in.pose)) return std::nullopt;
  ControlOutput out;
  if (p.goal_yaw) {
    const double err = wrapToPi(*p.goal_yaw - in.pose.theta);
    out.omega = std::clamp(turn_gain * err, -p.vehicle.omega_max, p.vehicle.omega_max);
  }
  return out;
}

bool goalPositionReached(const PlanningProblem& p, const Pose2& pose) {
  return (pose.position() - p.goal).norm() <= p.goal_tolerance;
}

namespace {
bool goalHeadingReached(const PlanningProblem& p, const Pose2& pose) {
  return !p.goal_yaw || std::abs(wrapToPi(*p.goal_yaw - pose.theta)) <= p.goal_yaw_tolerance;
}
}  // namespace

bool goalReached(const PlanningProblem& p, const Pose2& pose) {
  return goalPositionReached(p, pose) && goalHeadingReached(p, pose);
}

bool GoalLatch::update(const PlanningProblem& p, const Pose2& pose) {
  const double d = (pose.position() - p.goal).norm();
  held_ = d <= p.goal_tolerance || (held_ && d <= p.goal_tolerance + p.goal_latch_margin);
  return held_;
}

bool GoalLatch::goalReached(const PlanningProblem& p, const Pose2& pose) const {
  return held_ && goalHeadingReached(p, pose);
}

}  // namespace lightnav::planning
