// The navigator over the RobotInterface seam: with the pose invalid (localisation lost) it never
// asks the car to move and gives up after max_lost_time; with the pose valid again it drives on.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lightnav/nav/navigator.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/world/scenario_loader.h"
#include "lightnav/planning/scenario_problem.h"

using namespace lightnav;

namespace {

// A car that moves as commanded (unicycle) and whose localisation is lost in [lost_from, lost_to).
class FakeCar : public nav::RobotInterface {
 public:
  double lost_from = 1e9, lost_to = 1e9;
  std::vector<std::pair<double, double>> commands_while_lost;
  nav::RobotState state() override {
    nav::RobotState s;
    s.t = t_;
    s.pose = pose_;
    s.v = v_, s.omega = w_;
    s.pose_valid = !(t_ >= lost_from && t_ < lost_to);
    return s;
  }
  void sendVelocityCommand(double v, double omega) override {
    v_ = v, w_ = omega;
    if (t_ >= lost_from && t_ < lost_to && (v != 0 || omega != 0)) commands_while_lost.push_back({v, omega});
  }
  void waitForNextCycle(double period) override {
    pose_.x += v_ * std::cos(pose_.theta) * period;
    pose_.y += v_ * std::sin(pose_.theta) * period;
    pose_.theta += w_ * period;
    t_ += period;
  }
  Pose2 pose_;

 private:
  double t_ = 0, v_ = 0, w_ = 0;
};

struct PaperRoomT1 {
  world::Scenario scenario = world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini");
  planning::PlanningProblem problem = planning::problemFromScenario(scenario, *scenario.findTarget("t1"));
  std::unique_ptr<planning::GlobalPlanner> planner = planning::makePlanner("cbf", scenario.config);
  planning::PlanResult plan = planner->plan(problem);
  std::unique_ptr<planning::Controller> controller = planner->makeController(problem, plan);
};

nav::NavStatus runToEnd(nav::Navigator& nav) {
  nav::NavStatus st = nav::NavStatus::Running;
  for (int i = 0; i < 100000 && st == nav::NavStatus::Running; ++i) st = nav.cycle();
  return st;
}

}  // namespace

TEST(Navigator, StandsStillWhileLostAndGivesUpAfterMaxLostTime) {
  PaperRoomT1 s;
  FakeCar car;
  car.pose_ = s.problem.start;
  car.lost_from = 2.0;  // lost for good from t = 2 s
  nav::Navigator nav(car, *s.controller, s.problem, {0.05, 60.0, 1.5});
  EXPECT_EQ(runToEnd(nav), nav::NavStatus::Lost);
  EXPECT_TRUE(car.commands_while_lost.empty());
  EXPECT_NEAR(car.state().t, 2.0 + 1.5, 0.11);
}

TEST(Navigator, DrivesOnWhenTheLocalisationComesBack) {
  PaperRoomT1 s;
  FakeCar car;
  car.pose_ = s.problem.start;
  car.lost_from = 2.0, car.lost_to = 3.0;  // one second lost, shorter than max_lost_time
  nav::Navigator nav(car, *s.controller, s.problem, {0.05, 60.0, 1.5});
  const Pose2 before = [&] {
    while (car.state().t < 2.0) nav.cycle();
    return car.pose_;
  }();
  while (car.state().t < 2.9) nav.cycle();
  // Stopped within one cycle of losing the pose: the command of the last valid cycle carries the car
  // at most v_max * period.
  EXPECT_LT(std::hypot(car.pose_.x - before.x, car.pose_.y - before.y), s.problem.vehicle.v_max * 0.05 + 1e-9);
  EXPECT_EQ(runToEnd(nav), nav::NavStatus::GoalReached);
  EXPECT_TRUE(car.commands_while_lost.empty());
}
