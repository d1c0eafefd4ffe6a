// The artificial potential field baseline (Khatib 1986): the global trajectory is the rollout of the
// gradient-following ApfController on the unicycle model from start to target at a fixed dt.
#include <chrono>

#include "lightnav/common/stopwatch.h"
#include "lightnav/planning/apf/apf_controller.h"
#include "lightnav/planning/planner.h"
#include "lightnav/planning/rollout.h"

namespace lightnav::planning {
namespace {

class ApfPlanner : public GlobalPlanner {
 public:
  explicit ApfPlanner(const ApfOptions& o) : o_(o) {}
  std::string name() const override { return "apf"; }

  PlanResult plan(const PlanningProblem& problem) override {
    const auto t0 = std::chrono::steady_clock::now();
    ApfController controller(o_, problem);
    PlanResult r = rollout(controller, problem, RolloutOptions{o_.dt});
    // APF has no escape strategy: a stall here is a local minimum of the potential (or an oscillation
    // around one), reported as such rather than hidden.
    if (r.status == PlanStatus::Deadlock) r.message += " (APF stalled in a local minimum of its potential)";
    r.plan_time_ms = msSince(t0);
    return r;
  }

  std::unique_ptr<Controller> makeController(const PlanningProblem& problem, const PlanResult&) override {
    return std::make_unique<ApfController>(o_, problem);
  }

 private:
  ApfOptions o_;
};

}  // namespace

std::unique_ptr<GlobalPlanner> makeApfPlanner(const Config& config) {
  return std::make_unique<ApfPlanner>(ApfOptions::load(config));
}

}  // namespace lightnav::planning
