#pragma once
// Rolls a controller out on the unicycle model (the paper's eq. 1, integrated exactly over each
// step with the command held) from the problem's start until the goal, a stall or the time budget.
#include "lightnav/planning/planner.h"

namespace lightnav::planning {

// Exact unicycle motion over dt with (v, omega) held.
Pose2 integrateUnicycle(const Pose2& p, double v, double omega, double dt);

struct RolloutOptions {
  double dt = 0.05;  // controller period (s)
};

// The trajectory and status; plan_time_ms is left for the caller to fill.
PlanResult rollout(Controller& controller, const PlanningProblem& problem, const RolloutOptions& options);

}  // namespace lightnav::planning
