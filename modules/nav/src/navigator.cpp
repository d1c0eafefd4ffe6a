#include "lightnav/nav/navigator.h"

#include <algorithm>

namespace lightnav::nav {

TurnSearch turnSearch(double omega_max) {
  const double rate = 0.5 * omega_max;
  return {rate, 2 * kPi / rate + 1.0};
}

bool turnInPlaceIsClear(const planning::PlanningProblem& p, const Pose2& pose) {
  const double r = p.vehicle.safe_radius;
  const Vec2 c = pose.position();
  if (std::min({c.x - p.room.min_x, p.room.max_x - c.x, c.y - p.room.min_y, p.room.max_y - c.y}) < r) return false;
  for (const planning::MapObstacle& o : p.obstacles) {
    const double d = o.round ? (c - o.rect.center).norm() - 0.5 * o.rect.length : pointRectDistance(c, o.rect);
    if (d < r) return false;
  }
  return true;
}

Navigator::Navigator(RobotInterface& robot, planning::Controller& controller,
                     const planning::PlanningProblem& problem, const NavigatorOptions& options)
    : robot_(robot), controller_(controller), problem_(problem), options_(options),
      progress_(problem.deadlock_time, 0.02), last_valid_pose_(problem.start) {}

NavStatus Navigator::cycle() {
  const RobotState s = robot_.state();
  last_ = CycleRecord{s, 0.0, 0.0, false, false, {}};
  if (s.pose_valid) goal_latch_.update(problem_, s.pose);
  if (s.pose_valid && goal_latch_.goalReached(problem_, s.pose)) {
    robot_.stop();
    return NavStatus::GoalReached;
  }
  if (s.t >= options_.max_time) {
    robot_.stop();
    return NavStatus::Timeout;
  }
  if (!s.pose_valid) return whileLost(s);
  if (lost_since_ >= 0) {
    // Standing still (or searching) while lost is no stall: progress counts from the recovery on,
    // after the time to turn around (found again, the car may face away from its route).
    progress_ = planning::ProgressMonitor(problem_.deadlock_time, 0.02);
    progress_from_ = s.t + kPi / problem_.vehicle.omega_max;
    lost_since_ = -1;
  }
  last_valid_pose_ = s.pose;
  if (!goal_latch_.held() && s.t >= progress_from_ &&
      progress_.update(s.t, planning::distanceToGo(controller_, problem_, s.pose))) {
    robot_.stop();
    return NavStatus::Deadlock;
  }
  const planning::ControlOutput u = controller_.compute({s.t, s.pose, last_cmd_v_, last_cmd_omega_, goal_latch_.held()});
  last_.v = u.v;
  last_.omega = u.omega;
  last_.fallback = u.fallback;
  last_.local_path = controller_.localPath();
  last_cmd_v_ = u.v;
  last_cmd_omega_ = u.omega;
  robot_.sendVelocityCommand(u.v, u.omega);
  robot_.waitForNextCycle(options_.control_period);
  return NavStatus::Running;
}

NavStatus Navigator::whileLost(const RobotState& s) {
  if (lost_since_ < 0) lost_since_ = s.t;
  const double lostFor = s.t - lost_since_;
  const bool search = options_.search_turn_rate > 0;
  const double limit = search ? options_.search_after + options_.search_time : options_.max_lost_time;
  last_cmd_v_ = last_cmd_omega_ = 0;
  if (lostFor > limit) {
    robot_.stop();
    return NavStatus::Lost;
  }
  if (search && lostFor >= options_.search_after && turnInPlaceIsClear(problem_, last_valid_pose_)) {
    last_.omega = options_.search_turn_rate;
    last_.searching = true;
    last_cmd_omega_ = options_.search_turn_rate;
    robot_.sendVelocityCommand(0.0, options_.search_turn_rate);
  } else {
    robot_.stop();
  }
  robot_.waitForNextCycle(options_.control_period);
  return NavStatus::Running;
}

}  // namespace lightnav::nav
