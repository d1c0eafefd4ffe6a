// The paper's global planner: the trajectory is the rollout of the CLF-CBF-QP-SRP controller on the
// unicycle model from start to target at a fixed dt (section III.D-E).
#include <chrono>

#include "lightnav/common/stopwatch.h"
#include "lightnav/planning/cbf/clf_cbf_qp.h"
#include "lightnav/planning/planner.h"
#include "lightnav/planning/rollout.h"

namespace lightnav::planning {
namespace {

class CbfPlanner : public GlobalPlanner {
 public:
  explicit CbfPlanner(const CbfOptions& o) : o_(o) {}
  std::string name() const override { return "cbf"; }

  PlanResult plan(const PlanningProblem& problem) override {
    const auto t0 = std::chrono::steady_clock::now();
    ClfCbfController controller(o_, problem);
    PlanResult r;
    if (controller.noPath()) {
      // Not even the geometry the barriers enforce leaves a way: known before any step is rolled out.
      r.status = PlanStatus::NoPath;
      r.message = "no route to the goal around the SRP circles grown by what the barriers enforce";
      r.trajectory.push_back({0.0, problem.start, 0.0, 0.0});
    } else {
      r = rollout(controller, problem, RolloutOptions{o_.dt});
    }
    r.plan_time_ms = msSince(t0);
    return r;
  }

  std::unique_ptr<Controller> makeController(const PlanningProblem& problem, const PlanResult&) override {
    return std::make_unique<ClfCbfController>(o_, problem);
  }

 private:
  CbfOptions o_;
};

}  // namespace

std::unique_ptr<GlobalPlanner> makeCbfPlanner(const Config& config) {
  return std::make_unique<CbfPlanner>(CbfOptions::load(config));
}

}  // namespace lightnav::planning
