#include "lightnav/planning/apf/apf_controller.h"

#include <algorithm>
#include <cmath>

namespace lightnav::planning {

ApfController::ApfController(const ApfOptions& options, const PlanningProblem& problem)
    : o_(options), problem_(problem), potential_(options, problem) {}

ControlOutput ApfController::compute(const ControlInput& in) {
  ControlOutput out;
  const VehicleLimits& lim = problem_.vehicle;
  if (const auto hold = atGoalControl(problem_, in, o_.final_turn_gain)) return *hold;
  const Vec2 f = potential_.evaluate(in.pose.position()).force();
  // A vanishing force is the minimum itself: hold still (the progress monitor will call it).
  if (f.norm() < 1e-12) return out;
  const double err = wrapToPi(std::atan2(f.y, f.x) - in.pose.theta);
  out.omega = std::clamp(o_.k_heading * err, -lim.omega_max, lim.omega_max);
  const double d = (in.pose.position() - problem_.goal).norm();
  const double near_goal = o_.goal_slowdown > 0 ? std::min(1.0, d / o_.goal_slowdown) : 1.0;
  out.v = std::clamp(lim.v_max * std::max(0.0, std::cos(err)) * near_goal, lim.v_min, lim.v_max);
  return out;
}

}  // namespace lightnav::planning
