#include "lightnav/planning/rollout.h"

#include <cmath>

#include "lightnav/planning/progress_monitor.h"

namespace lightnav::planning {

Pose2 integrateUnicycle(const Pose2& p, double v, double omega, double dt) {
  Pose2 n = p;
  if (std::abs(omega) < 1e-9) {
    n.x += v * std::cos(p.theta) * dt;
    n.y += v * std::sin(p.theta) * dt;
  } else {
    const double th1 = p.theta + omega * dt;
    n.x += v / omega * (std::sin(th1) - std::sin(p.theta));
    n.y -= v / omega * (std::cos(th1) - std::cos(p.theta));
  }
  n.theta = wrapToPi(p.theta + omega * dt);
  return n;
}

PlanResult rollout(Controller& controller, const PlanningProblem& problem, const RolloutOptions& options) {
  PlanResult r;
  ProgressMonitor progress(problem.deadlock_time, 0.02);
  Pose2 pose = problem.start;
  double t = 0, v = 0, omega = 0;
  const int maxSteps = int(std::ceil(problem.max_time / options.dt));
  r.status = PlanStatus::Timeout;
  r.message = "time budget of " + std::to_string(problem.max_time) + " s used up";
  for (int k = 0; k <= maxSteps; ++k) {
    if (goalReached(problem, pose)) {
      r.status = PlanStatus::Reached;
      r.message = "goal reached";
      break;
    }
    if (k == maxSteps) break;
    const ControlOutput u = controller.compute({t, pose, v, omega});
    if (u.fallback) ++r.infeasible_steps;
    v = u.v;
    omega = u.omega;
    r.trajectory.push_back({t, pose, v, omega});
    pose = integrateUnicycle(pose, v, omega, options.dt);
    t += options.dt;
    if (!goalPositionReached(problem, pose) && progress.update(t, distanceToGo(controller, problem, pose))) {
      r.status = PlanStatus::Deadlock;
      r.message = "no progress toward the goal for " + std::to_string(problem.deadlock_time) + " s";
      break;
    }
  }
  r.trajectory.push_back({t, pose, 0.0, 0.0});
  return r;
}

}  // namespace lightnav::planning
