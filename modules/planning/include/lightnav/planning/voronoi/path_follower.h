#pragma once
// Pure pursuit along a polyline (Coulter 1992): the unicycle steers on the arc through the point one
// look-ahead distance further along the path, omega = v * 2 sin(alpha) / L, with v reduced to keep
// |omega| <= omega_max; it turns on the spot while that point is far off its heading, and slows down
// near the goal. Progress along the path only moves forward, so a path passing near itself is not
// short-cut.
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/planning/planner.h"
#include "lightnav/planning/voronoi/voronoi_options.h"

namespace lightnav::planning {

class PathFollower : public Controller {
 public:
  // An empty or one-point path makes a follower that stays still.
  PathFollower(const VoronoiOptions& options, const PlanningProblem& problem, std::vector<Vec2> path);
  ControlOutput compute(const ControlInput& in) override;
  // Remaining length along the path from the current progress point (a detour is progress too).
  std::optional<double> distanceToGo(const Pose2& pose) const override;

 private:
  Vec2 pointAt(double s) const;  // the path point at arc length s (clamped to the ends)
  void advanceProgress(const Vec2& p);
  VoronoiOptions o_;
  PlanningProblem problem_;
  std::vector<Vec2> path_;
  std::vector<double> arc_;      // cumulative arc length at each point (m)
  std::size_t progress_ = 0;     // index of the path point nearest the car, never decreasing
};

}  // namespace lightnav::planning
