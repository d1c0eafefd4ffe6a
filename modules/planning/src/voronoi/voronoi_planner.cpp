// The Voronoi-roadmap baseline: the shortest path along the generalised Voronoi diagram of the
// rasterised map, driven by pure pursuit; the global trajectory is the rollout of that follower on
// the unicycle model at a fixed dt.
#include <chrono>

#include "lightnav/common/error.h"
#include "lightnav/common/stopwatch.h"
#include "lightnav/planning/planner.h"
#include "lightnav/planning/rollout.h"
#include "lightnav/planning/voronoi/path_follower.h"
#include "lightnav/planning/voronoi/voronoi_roadmap.h"

namespace lightnav::planning {
namespace {

class VoronoiPlanner : public GlobalPlanner {
 public:
  explicit VoronoiPlanner(const VoronoiOptions& o) : o_(o) {}
  std::string name() const override { return "voronoi"; }

  PlanResult plan(const PlanningProblem& problem) override {
    const auto t0 = std::chrono::steady_clock::now();
    PlanResult r;
    const RoadmapPath path = roadmap(problem, r);
    if (path.found) {
      PathFollower follower(o_, problem, path.points);
      r = rollout(follower, problem, RolloutOptions{o_.dt});
    } else {
      r.trajectory.push_back({0.0, problem.start, 0.0, 0.0});
    }
    r.plan_time_ms = msSince(t0);
    return r;
  }

  // The follower tracks the roadmap path itself (searched again: the search is deterministic, so it
  // is the plan's path), not the rollout, so the driven car does not cut the plan's corners twice.
  std::unique_ptr<Controller> makeController(const PlanningProblem& problem, const PlanResult&) override {
    PlanResult ignored;
    RoadmapPath path = roadmap(problem, ignored);
    return std::make_unique<PathFollower>(o_, problem, path.found ? std::move(path.points) : std::vector<Vec2>{});
  }

 private:
  // The roadmap path, or a reason in `r` (Infeasible: no path; Failed: the grid cannot be built).
  RoadmapPath roadmap(const PlanningProblem& problem, PlanResult& r) const {
    RoadmapPath path;
    try {
      path = planVoronoiPath(problem, o_);
      if (!path.found) r.status = PlanStatus::Infeasible;
    } catch (const Error& e) {
      path.message = e.what();
      r.status = PlanStatus::Failed;
    }
    r.message = path.message;
    return path;
  }

  VoronoiOptions o_;
};

}  // namespace

std::unique_ptr<GlobalPlanner> makeVoronoiPlanner(const Config& config) {
  return std::make_unique<VoronoiPlanner>(VoronoiOptions::load(config));
}

}  // namespace lightnav::planning
