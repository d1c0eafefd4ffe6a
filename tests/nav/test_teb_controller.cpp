// nav::TebController: its reference (it ends at the goal) and its progress measure (distanceToGo,
// which the navigator's deadlock check reads) across a global re-plan onto a longer reference.
#include <gtest/gtest.h>

#include <cmath>

#include "lightnav/nav/local_obstacle_layer.h"
#include "lightnav/nav/teb_controller.h"

using namespace lightnav;

namespace {

planning::PlanResult straightPlan(const std::vector<Vec2>& points, planning::PlanStatus status) {
  planning::PlanResult plan;
  plan.status = status;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 d = points[i + 1] - points[i];
    const int steps = int(std::ceil(d.norm() / 0.05));
    for (int k = 0; k < steps; ++k) {
      const Vec2 p = points[i] + d * (double(k) / steps);
      plan.trajectory.push_back({0.0, {p.x, p.y, std::atan2(d.y, d.x)}, 0.0, 0.0});
    }
  }
  const Vec2 last = points.back(), before = points[points.size() - 2];
  plan.trajectory.push_back({0.0, {last.x, last.y, std::atan2(last.y - before.y, last.x - before.x)}, 0.0, 0.0});
  return plan;
}

// A global planner whose every plan is the same detour to the goal.
class DetourPlanner : public planning::GlobalPlanner {
 public:
  explicit DetourPlanner(planning::PlanResult detour) : detour_(std::move(detour)) {}
  std::string name() const override { return "detour"; }
  planning::PlanResult plan(const planning::PlanningProblem&) override { return detour_; }
  std::unique_ptr<planning::Controller> makeController(const planning::PlanningProblem&,
                                                       const planning::PlanResult&) override {
    return nullptr;
  }

 private:
  planning::PlanResult detour_;
};

}  // namespace

// The first plan ends 3 m short of the goal, so the controller re-plans at once, onto a 10 m detour.
// The distance to go must not jump by the detour's extra length (the navigator would read that as
// no progress until the car had driven it, and end the run in a "deadlock" while the car drives),
// and must fall as the car drives along the detour.
TEST(TebController, ARePlanOntoALongerDetourKeepsTheProgressMeasureContinuous) {
  planning::PlanningProblem problem;
  problem.start = {0, 0, 0};
  problem.goal = {4, 0};
  const planning::PlanResult shortPlan = straightPlan({{0, 0}, {1, 0}}, planning::PlanStatus::Deadlock);
  DetourPlanner replanner(straightPlan({{0, 0}, {0, 3}, {4, 3}, {4, 0}}, planning::PlanStatus::Reached));
  nav::LocalObstacleLayer layer({-5, 5, -5, 5}, {}, {});
  nav::TebController controller(problem, shortPlan, {}, &layer, &replanner);

  const double before = *controller.distanceToGo(problem.start);
  EXPECT_NEAR(before, 4.0, 1e-9);  // along the short plan, then straight to the goal
  controller.compute({0.0, problem.start, 0.0, 0.0});
  ASSERT_EQ(controller.replans(), 1);
  EXPECT_NEAR(*controller.distanceToGo(problem.start), before, 1e-9);  // not 10 m

  const Pose2 along{0, 1, kPi / 2};  // 1 m up the detour
  controller.compute({2.0, along, 0.5, 0.0});
  EXPECT_NEAR(*controller.distanceToGo(along), before - 1.0, 0.06);  // reference samples 5 cm apart
}

// A global plan stops once it is within the goal tolerance; the band ends where the reference does
// and the car comes to rest there, so a reference ending at the plan's last sample would leave the
// car just inside the tolerance or, a millimetre off, just outside it ("deadlock" at the goal,
// measured on paper_room_moving t1). The reference must run on to the goal itself.
TEST(TebController, TheReferenceEndsAtTheGoalNotWhereThePlanStoppedInsideTheTolerance) {
  planning::PlanningProblem problem;
  problem.start = {0, 0, 0};
  problem.goal = {2, 0};
  problem.goal_tolerance = 0.1;
  const planning::PlanResult plan = straightPlan({{0, 0}, {1.901, 0}}, planning::PlanStatus::Reached);
  nav::TebController controller(problem, plan, {}, nullptr, nullptr);
  // Along the reference: 1.901 m of plan and the 0.099 m on to the goal (1.901 if it ended with the plan).
  EXPECT_NEAR(*controller.distanceToGo(problem.start), 2.0, 1e-9);
}
