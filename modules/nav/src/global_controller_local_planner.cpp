// `local_planner = none`: no local planner; the global planner's own feedback controller drives the
// car (for cbf the CLF-CBF-QP evaluated online at the current state, the paper's experiment).
#include "lightnav/nav/local_planner.h"

namespace lightnav::nav {
namespace {

class GlobalControllerLocalPlanner : public LocalPlanner {
 public:
  bool usesObstacleLayer() const override { return false; }
  std::unique_ptr<planning::Controller> makeController(const LocalPlannerContext& c) override {
    return c.global_planner.makeController(c.problem, c.plan);
  }
};

}  // namespace

std::unique_ptr<LocalPlanner> makeGlobalControllerLocalPlanner(const Config& /*config*/) {
  return std::make_unique<GlobalControllerLocalPlanner>();
}

}  // namespace lightnav::nav
