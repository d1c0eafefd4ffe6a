#include "lightnav/planning/voronoi/path_follower.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace lightnav::planning {

PathFollower::PathFollower(const VoronoiOptions& options, const PlanningProblem& problem, std::vector<Vec2> path)
    : o_(options), problem_(problem), path_(std::move(path)) {
  arc_.resize(path_.size(), 0.0);
  for (std::size_t i = 1; i < path_.size(); ++i) arc_[i] = arc_[i - 1] + (path_[i] - path_[i - 1]).norm();
}

Vec2 PathFollower::pointAt(double s) const {
  if (s <= 0) return path_.front();
  if (s >= arc_.back()) return path_.back();
  const std::size_t j = std::size_t(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin());  // arc_[j-1] <= s < arc_[j]
  const double seg = arc_[j] - arc_[j - 1];
  const double f = seg > 0 ? (s - arc_[j - 1]) / seg : 0.0;
  return path_[j - 1] + (path_[j] - path_[j - 1]) * f;
}

void PathFollower::advanceProgress(const Vec2& p) {
  // Only a window ahead of the current progress is searched: the nearest point overall could be on
  // a later stretch of the path that passes close by.
  const double window = arc_[progress_] + 2 * o_.lookahead + 0.5;
  double best = (path_[progress_] - p).norm();
  for (std::size_t j = progress_ + 1; j < path_.size() && arc_[j] <= window; ++j) {
    const double d = (path_[j] - p).norm();
    if (d < best) best = d, progress_ = j;
  }
}

std::optional<double> PathFollower::distanceToGo(const Pose2& pose) const {
  if (path_.size() < 2) return std::nullopt;
  return arc_.back() - arc_[progress_] + (pose.position() - path_[progress_]).norm();
}

ControlOutput PathFollower::compute(const ControlInput& in) {
  ControlOutput out;
  const VehicleLimits& lim = problem_.vehicle;
  if (const auto hold = atGoalControl(problem_, in, o_.final_turn_gain)) return *hold;
  if (path_.size() < 2) return out;
  const Vec2 p = in.pose.position();
  advanceProgress(p);
  const Vec2 d = pointAt(arc_[progress_] + o_.lookahead) - p;
  const double alpha = wrapToPi(std::atan2(d.y, d.x) - in.pose.theta);
  if (std::abs(alpha) > deg2rad(o_.turn_in_place_deg)) {
    // Nearly behind the car the bearing's sign flips from cycle to cycle: keep the way it turns.
    const bool behind = std::abs(alpha) > deg2rad(160) && in.last_omega != 0 && in.last_v == 0;
    const double turn = behind ? std::copysign(std::abs(alpha), in.last_omega) : alpha;
    out.omega = std::clamp(o_.turn_gain * turn, -lim.omega_max, lim.omega_max);
    return out;
  }
  const double to_goal = (p - problem_.goal).norm();
  double v = lim.v_max * (o_.goal_slowdown > 0 ? std::min(1.0, to_goal / o_.goal_slowdown) : 1.0);
  const double curvature = 2 * std::sin(alpha) / std::max(d.norm(), 1e-6);
  double omega = v * curvature;
  if (std::abs(omega) > lim.omega_max) {  // keep the arc, slow down along it
    v *= lim.omega_max / std::abs(omega);
    omega = std::copysign(lim.omega_max, omega);
  }
  out.v = std::clamp(v, lim.v_min, lim.v_max);
  out.omega = omega;
  return out;
}

}  // namespace lightnav::planning
